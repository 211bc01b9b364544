# Built-in plugins. Each must exist: a missing folder is a configure error (tests link their cores).
# odekit is the shared ODE toolkit the physical tasks link (a static library, not a plugin).
foreach(dir envs/odekit envs/pendulum envs/navigation envs/extraction envs/push envs/lift envs/door
            algorithms/random algorithms/common algorithms/sac algorithms/td3 algorithms/gqe algorithms/oefd algorithms/cql
            generators/sig generators/mbpo)
  add_subdirectory(${dir})
endforeach()
