# SAC: the class lives in a static library so tests and benchmarks link it directly; the plugin
# module adds only the entry point.
add_library(siglab_sac_core STATIC sac.cpp)
target_include_directories(siglab_sac_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siglab_sac_core PUBLIC siglab_nn siglab_rl siglab_actor_critic_common siglab::sdk nlohmann_json::nlohmann_json)

siglab_add_plugin(siglab_sac SOURCES plugin.cpp LINK siglab_sac_core)
