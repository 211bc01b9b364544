# siglab_checkpoint_bench: checkpoint size and write time at 100,000 transitions, and its share of
# a run's time at trainer.checkpoint_every = 10000.
add_executable(siglab_checkpoint_bench checkpoint_bench.cpp)
target_link_libraries(siglab_checkpoint_bench PRIVATE siglab_run)
target_compile_definitions(siglab_checkpoint_bench PRIVATE SIGLAB_BENCH_PLUGIN_DIR="${SIGLAB_PLUGIN_OUTPUT_DIR}")
