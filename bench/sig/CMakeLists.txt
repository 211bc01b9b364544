# siglab_sig_bench: SAC alone vs SAC + SIG wall time per timestep at Lift's dimensions.
if(NOT (TARGET siglab_sig_core AND TARGET siglab_sac_core))
  return()
endif()
add_executable(siglab_sig_bench sig_bench.cpp)
target_link_libraries(siglab_sig_bench PRIVATE siglab_sig_core siglab_sac_core siglab_rl)

# siglab_rim_bench: RIM l1 vs levels (class weightings, confidences) on a synthetic sparse task.
add_executable(siglab_rim_bench rim_bench.cpp)
target_link_libraries(siglab_rim_bench PRIVATE siglab_sig_core)
target_include_directories(siglab_rim_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
