# Env step throughput (random or scripted actions), one core, through the C table.
siglab_portable_floating_point()  # CPU-independent trajectories (root CMakeLists.txt)
add_executable(siglab_bench_envs env_steps.cpp)
target_link_libraries(siglab_bench_envs PRIVATE siglab_navigation_core siglab_extraction_core siglab_push_core
  siglab_lift_core siglab_door_core)
