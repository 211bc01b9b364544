# Built-in plugins. Each folder joins the build once it has a CMakeLists.txt.
# odekit is the shared ODE toolkit the physical tasks link (a static library, not a plugin).
foreach(dir envs/odekit envs/pendulum envs/navigation envs/extraction envs/push envs/lift envs/door
            algorithms/random algorithms/sac algorithms/td3 algorithms/gqe algorithms/oefd algorithms/cql
            generators/sig)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
