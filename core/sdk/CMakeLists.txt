# Header-only C++ helpers that turn a C++ class into a C-ABI plugin.
add_library(siglab_sdk INTERFACE)
add_library(siglab::sdk ALIAS siglab_sdk)
set_target_properties(siglab_sdk PROPERTIES EXPORT_NAME sdk)
target_include_directories(siglab_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(siglab_sdk INTERFACE siglab_abi siglab_base nlohmann_json::nlohmann_json)
target_compile_features(siglab_sdk INTERFACE cxx_std_20)
install(TARGETS siglab_sdk EXPORT siglabTargets)
install(DIRECTORY include/siglab/sdk DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/siglab)
