# odekit: the ODE toolkit the physical tasks share (a static library linked into each plugin).
siglab_portable_floating_point()  # CPU-independent trajectories (root CMakeLists.txt)
add_library(siglab_odekit STATIC
  ode_runtime.cpp
  world.cpp
  bodies.cpp
  gripper.cpp
  tabletop.cpp
  tabletop_env.cpp
  scene.cpp
  panda.cpp
  stops.cpp
  arm_controller.cpp
  arm.cpp
  arm_task.cpp
  arm_env.cpp)
target_include_directories(siglab_odekit PUBLIC ${PROJECT_SOURCE_DIR}/plugins/envs)
target_link_libraries(siglab_odekit PUBLIC PkgConfig::ODE siglab::sdk Eigen3::Eigen)
# Its code ends up inside plugin modules built with hidden visibility.
set_target_properties(siglab_odekit PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# GCC 12 reports a false -Wmaybe-uninitialized inside its own avx512fintrin.h (_mm512_undefined_pd,
# GCC bug 105593, fixed in 13) wherever Eigen's 8-double packets get inlined, as in the arm's
# fixed-size 6x7 and 6x6 algebra under -march=native. Public: code including the arm headers
# instantiates the same templates.
target_compile_options(siglab_odekit PUBLIC
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-maybe-uninitialized>)

# siglab_add_ode_task(<name>): the ODE task in plugins/envs/<name>: its class (<name>.cpp) as the
# static library siglab_<name>_core, which tests use through the SDK's C table, and the plugin
# module siglab_<name> around it (plugin.cpp). A macro, not a function: the portable
# floating-point flags are a property of the calling folder.
macro(siglab_add_ode_task name)
  siglab_portable_floating_point()  # CPU-independent trajectories (root CMakeLists.txt)
  add_library(siglab_${name}_core STATIC ${name}.cpp)
  target_include_directories(siglab_${name}_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(siglab_${name}_core PUBLIC siglab_odekit)
  set_target_properties(siglab_${name}_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  siglab_add_plugin(siglab_${name} SOURCES plugin.cpp LINK siglab_${name}_core)
endmacro()
