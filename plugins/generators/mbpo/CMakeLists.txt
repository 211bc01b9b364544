# MBPO, Model-Based Policy Optimization (plugins/generators/mbpo/README.md). As with SIG, the classes live in a
# static library so tests and the benchmark link them directly; the plugin module adds only the entry point.
add_library(siglab_mbpo_core STATIC
  mbpo_config.cpp
  gaussian_ensemble.cpp
  ensemble_training.cpp
  model_rollout.cpp
  mbpo.cpp)
target_include_directories(siglab_mbpo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siglab_mbpo_core PUBLIC siglab_nn siglab::sdk nlohmann_json::nlohmann_json)

siglab_add_plugin(siglab_mbpo SOURCES plugin.cpp LINK siglab_mbpo_core)
