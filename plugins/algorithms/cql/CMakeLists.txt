# CQL(H) on SAC; the class lives in a static library (tests link it).
add_library(siglab_cql_core STATIC cql.cpp conservative_penalty.cpp)
target_include_directories(siglab_cql_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siglab_cql_core PUBLIC siglab_sac_core)

siglab_add_plugin(siglab_cql SOURCES plugin.cpp LINK siglab_cql_core)
