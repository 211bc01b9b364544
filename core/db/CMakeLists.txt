# siglab_db: the SQLite experiment store (open/migrate, batched run writers, merging run files).
# The schema and its migrations are compiled into the library, so a host needs no schemas/
# directory at run time.

# siglab_embed_sql(<function> <file>): defines siglab::db::detail::<function>() returning the
# file's text; the generated source is appended to SIGLAB_DB_SQL_SOURCES.
function(siglab_embed_sql function file)
  # Editing the file re-runs CMake, which regenerates the embedded copy.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} SIGLAB_SQL_TEXT)
  # The raw string literal ends at )siglab_sql" ; the SQL must not contain that sequence.
  string(FIND "${SIGLAB_SQL_TEXT}" ")siglab_sql\"" delim_at)
  if(NOT delim_at EQUAL -1)
    message(FATAL_ERROR "${file} contains the raw-string delimiter )siglab_sql\"")
  endif()
  set(SIGLAB_SQL_FUNCTION ${function})
  set(SIGLAB_SQL_FILE ${file})
  configure_file(schema_sql.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/${function}.cpp @ONLY)
  set(SIGLAB_DB_SQL_SOURCES ${SIGLAB_DB_SQL_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/${function}.cpp PARENT_SCOPE)
endfunction()

set(SIGLAB_DB_SQL_SOURCES)
siglab_embed_sql(schema_v1_sql ${PROJECT_SOURCE_DIR}/schemas/experiment.sql)
siglab_embed_sql(migration_002_sweep_sql ${PROJECT_SOURCE_DIR}/schemas/migrations/002_sweep.sql)
siglab_embed_sql(migration_003_sig_levels_sql ${PROJECT_SOURCE_DIR}/schemas/migrations/003_sig_levels.sql)

add_library(siglab_db STATIC
  experiment_db.cpp
  merge.cpp
  migrations.cpp
  run_keys.cpp
  run_resume.cpp
  run_writer.cpp
  sqlite_stmt.cpp
  ${SIGLAB_DB_SQL_SOURCES})
add_library(siglab::db ALIAS siglab_db)
# Its own include root only: <siglab/db/xxx.hpp>. Not installed: no plugin links the host's store.
target_include_directories(siglab_db PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(siglab_db PUBLIC SQLite::SQLite3 PRIVATE nlohmann_json::nlohmann_json)
target_compile_features(siglab_db PUBLIC cxx_std_20)
