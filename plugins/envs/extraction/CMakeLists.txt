# Extraction: the task class as a static library (tests use it through the SDK's C table) and the
# plugin module around it.
siglab_portable_floating_point()  # CPU-independent trajectories (root CMakeLists.txt)
add_library(siglab_extraction_core STATIC extraction.cpp)
target_include_directories(siglab_extraction_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(siglab_extraction_core PUBLIC siglab_odekit)
set_target_properties(siglab_extraction_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
siglab_add_plugin(siglab_extraction SOURCES plugin.cpp LINK siglab_extraction_core)
