# siglab_db: the SQLite experiment store (open/migrate, batched run writers).
# The schema is compiled into the library, so a host needs no schemas/ directory at run time.
set(SIGLAB_SCHEMA_FILE ${PROJECT_SOURCE_DIR}/schemas/experiment.sql)
# Editing the schema re-runs CMake, which regenerates the embedded copy.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SIGLAB_SCHEMA_FILE})
file(READ ${SIGLAB_SCHEMA_FILE} SIGLAB_SCHEMA_SQL)
# The raw string literal ends at )siglab_sql" ; the SQL must not contain that sequence.
string(FIND "${SIGLAB_SCHEMA_SQL}" ")siglab_sql\"" SIGLAB_SCHEMA_DELIM_AT)
if(NOT SIGLAB_SCHEMA_DELIM_AT EQUAL -1)
  message(FATAL_ERROR "${SIGLAB_SCHEMA_FILE} contains the raw-string delimiter )siglab_sql\"")
endif()
configure_file(schema_sql.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/schema_sql.cpp @ONLY)

add_library(siglab_db STATIC
  experiment_db.cpp
  migrations.cpp
  run_writer.cpp
  sqlite_stmt.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/schema_sql.cpp)
add_library(siglab::db ALIAS siglab_db)
target_include_directories(siglab_db PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(siglab_db PUBLIC SQLite::SQLite3 PRIVATE nlohmann_json::nlohmann_json)
target_compile_features(siglab_db PUBLIC cxx_std_20)
