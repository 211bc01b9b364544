# siglab_nn: the float32 network toolkit plugins link (Eigen MLP, Adam, tanh-Gaussian head).
add_library(siglab_nn STATIC
  adam.cpp
  blocking.cpp
  dense.cpp
  gemm.cpp
  init.cpp
  mlp.cpp
  param_ops.cpp
  q_function.cpp
  tanh_gaussian.cpp
  twin_critic.cpp)
add_library(siglab::nn ALIAS siglab_nn)
set_target_properties(siglab_nn PROPERTIES EXPORT_NAME nn)
# Its own include root only: <siglab/nn/xxx.hpp>, and <siglab/base/...> through siglab_base. A
# target that wants rl's headers links siglab_rl.
target_include_directories(siglab_nn PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(siglab_nn PUBLIC Eigen3::Eigen siglab_base)
target_compile_features(siglab_nn PUBLIC cxx_std_20)
# GCC 12's AVX-512 intrinsics headers initialise "undefined" vectors as `__m512 __Y = __Y;`, which
# -Wmaybe-uninitialized reports in every Eigen kernel inlined into our code (GCC bug 105593, fixed
# in GCC 13). PUBLIC: every target that instantiates Eigen expressions from these headers gets it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(siglab_nn PUBLIC -Wno-maybe-uninitialized)
endif()
# Eigen's GEMM packs its operands into blocks it allocates per product: on the heap when they exceed
# EIGEN_STACK_ALLOCATION_LIMIT (128 KiB by default), which a 256x256x256 product does (2 mallocs
# per GEMM, ~40 per SAC update). Raised so the blocks (at most ~1 MiB together, bounded by the
# cache-sized blocking) live on the stack: updates then make no allocation at all (alloc_test.cpp).
# Threads running updates need a stack of a few MiB (the Linux default is 8 MiB). PUBLIC, because
# every translation unit that instantiates these products must agree on it (one definition rule).
target_compile_definitions(siglab_nn PUBLIC EIGEN_STACK_ALLOCATION_LIMIT=2097152)
# Installed: the library was compiled with -march=native when SIGLAB_NATIVE is on, and Eigen's
# alignment (EIGEN_MAX_ALIGN_BYTES) follows the instruction set, so code that builds against it
# must use the same one: a matrix allocated with one alignment and freed with another corrupts the
# heap. The in-tree build already compiles everything with it.
if(SIGLAB_NATIVE)
  target_compile_options(siglab_nn INTERFACE $<INSTALL_INTERFACE:-march=native>)
endif()
install(TARGETS siglab_nn EXPORT siglabTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/siglab/nn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/siglab)
# adam.cpp's single loop vectorises only without errno semantics for std::sqrt (the value is the same).
set_source_files_properties(adam.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
