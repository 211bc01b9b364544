# GQE: SAC with a lambda-return target; the class lives in a static library (tests link it).
add_library(siglab_gqe_core STATIC gqe.cpp bootstrap_rows.cpp)
target_include_directories(siglab_gqe_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siglab_gqe_core PUBLIC siglab_sac_core)

siglab_add_plugin(siglab_gqe SOURCES plugin.cpp LINK siglab_gqe_core)
