add_subdirectory(envs/pendulum)
add_subdirectory(algorithms/random)
