# siglab_base: what siglab::nn and siglab::rl share, header-only and free of the SDK's JSON:
# sdk::Rng (random.hpp) and the checkpoint byte writer/reader (bytes.hpp).
add_library(siglab_base INTERFACE)
add_library(siglab::base ALIAS siglab_base)
set_target_properties(siglab_base PROPERTIES EXPORT_NAME base)
target_include_directories(siglab_base INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(siglab_base INTERFACE cxx_std_20)
install(TARGETS siglab_base EXPORT siglabTargets)
install(DIRECTORY include/siglab/base DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/siglab)
