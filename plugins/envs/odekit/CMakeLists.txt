# odekit: the ODE toolkit the physical tasks share (a static library linked into each plugin).
add_library(siglab_odekit STATIC
  ode_runtime.cpp
  world.cpp
  bodies.cpp
  gripper.cpp
  tabletop.cpp
  scene.cpp)
target_include_directories(siglab_odekit PUBLIC ${PROJECT_SOURCE_DIR}/plugins/envs)
target_link_libraries(siglab_odekit PUBLIC PkgConfig::ODE siglab::sdk)
# Its code ends up inside plugin modules built with hidden visibility.
set_target_properties(siglab_odekit PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
