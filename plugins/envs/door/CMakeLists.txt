# Door: the task class as a static library (tests use it through the SDK's C table) and the
# plugin module around it.
siglab_portable_floating_point()  # CPU-independent trajectories (root CMakeLists.txt)
add_library(siglab_door_core STATIC door.cpp)
target_include_directories(siglab_door_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siglab_door_core PUBLIC siglab_odekit)
set_target_properties(siglab_door_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
siglab_add_plugin(siglab_door SOURCES plugin.cpp LINK siglab_door_core)
