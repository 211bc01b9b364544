# siglab_mbpo_bench: MBPO's model training, rollouts and policy updates per env step at its defaults,
# beside SIG's per-timestep work, at Lift's or Navigation's dimensions.
if(NOT (TARGET siglab_mbpo_core AND TARGET siglab_sig_core AND TARGET siglab_sac_core))
  return()
endif()
add_executable(siglab_mbpo_bench mbpo_bench.cpp)
target_link_libraries(siglab_mbpo_bench PRIVATE siglab_mbpo_core siglab_sig_core siglab_sac_core siglab_rl)
