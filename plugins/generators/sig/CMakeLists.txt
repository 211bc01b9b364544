# SIG, the Sample-Imagined Generator (plugins/generators/sig/README.md). The classes live in a static library so tests
# and the benchmark link them directly; the plugin module adds only the entry point.
add_library(siglab_sig_core STATIC
  sig_config.cpp
  standardizer.cpp
  ssg.cpp
  reward_model.cpp
  reward_filter.cpp
  holdout.cpp
  loss_stats.cpp
  sii.cpp
  imagination.cpp
  sig.cpp)
target_include_directories(siglab_sig_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siglab_sig_core PUBLIC siglab_nn siglab::sdk nlohmann_json::nlohmann_json)

siglab_add_plugin(siglab_sig SOURCES plugin.cpp LINK siglab_sig_core)
