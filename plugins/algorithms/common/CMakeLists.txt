# What SAC and TD3 share outside their update math (header-only): config keys, info, batch check,
# checkpoint framing (actor_critic.hpp), and the state, accessors and TD target of both
# (actor_critic_base.hpp).
add_library(siglab_actor_critic_common INTERFACE)
target_include_directories(siglab_actor_critic_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siglab_actor_critic_common INTERFACE siglab_nn siglab_rl siglab_base siglab::sdk)
