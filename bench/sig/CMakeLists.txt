# siglab_sig_bench: SAC alone vs SAC + SIG wall time per timestep at Lift's dimensions.
if(NOT (TARGET siglab_sig_core AND TARGET siglab_sac_core))
  return()
endif()
add_executable(siglab_sig_bench sig_bench.cpp)
target_link_libraries(siglab_sig_bench PRIVATE siglab_sig_core siglab_sac_core)
