# Lift: the task class as a static library (tests use it through the SDK's C table) and the
# plugin module around it.
siglab_portable_floating_point()  # CPU-independent trajectories (root CMakeLists.txt)
add_library(siglab_lift_core STATIC lift.cpp)
target_include_directories(siglab_lift_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siglab_lift_core PUBLIC siglab_odekit)
set_target_properties(siglab_lift_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
siglab_add_plugin(siglab_lift SOURCES plugin.cpp LINK siglab_lift_core)
