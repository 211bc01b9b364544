# Sweep figures: wall time of one grid with 1 and 2 local workers, per-cell overhead. A program.
add_executable(sweep_bench sweep_bench.cpp)
target_compile_definitions(sweep_bench PRIVATE SIGLAB_BENCH_HOST="$<TARGET_FILE:siglab>")
add_dependencies(sweep_bench siglab siglab_pendulum siglab_random)
