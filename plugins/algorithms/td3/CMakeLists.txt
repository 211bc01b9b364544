# TD3: the class lives in a static library so tests and benchmarks link it directly; the plugin
# module adds only the entry point.
add_library(siglab_td3_core STATIC td3.cpp)
target_include_directories(siglab_td3_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siglab_td3_core PUBLIC siglab_nn siglab_rl siglab_actor_critic_common siglab::sdk nlohmann_json::nlohmann_json)

siglab_add_plugin(siglab_td3 SOURCES plugin.cpp LINK siglab_td3_core)
