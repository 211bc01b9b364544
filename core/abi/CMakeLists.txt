# The C contract between host and plugins: headers only.
add_library(siglab_abi INTERFACE)
add_library(siglab::abi ALIAS siglab_abi)
set_target_properties(siglab_abi PROPERTIES EXPORT_NAME abi)
target_include_directories(siglab_abi INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS siglab_abi EXPORT siglabTargets)
install(DIRECTORY include/siglab/abi DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/siglab)
