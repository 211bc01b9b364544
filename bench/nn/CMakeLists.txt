# siglab_nn_bench: SAC/TD3 update speed, GEMM shapes, Adam; prints figures, asserts nothing.
if(NOT (TARGET siglab_sac_core AND TARGET siglab_td3_core))
  return()
endif()
add_executable(siglab_nn_bench nn_bench.cpp)
target_link_libraries(siglab_nn_bench PRIVATE siglab_sac_core siglab_td3_core)

# The same code compiled with OpenMP, the only way Eigen's GEMM uses more than one thread
# (Eigen::setNbThreads is a no-op without it). Plugins stay single-threaded: a sweep runs one
# process per core, and libgomp inside dlopen'ed modules is a liability.
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  set(_sources "")
  foreach(lib siglab_nn siglab_sac_core siglab_td3_core)
    get_target_property(_dir ${lib} SOURCE_DIR)
    get_target_property(_srcs ${lib} SOURCES)
    foreach(s ${_srcs})
      list(APPEND _sources ${_dir}/${s})
    endforeach()
  endforeach()
  add_executable(siglab_nn_bench_omp nn_bench.cpp ${_sources})
  target_include_directories(siglab_nn_bench_omp PRIVATE ${PROJECT_SOURCE_DIR}/core/base/include
    ${PROJECT_SOURCE_DIR}/core/nn/include ${PROJECT_SOURCE_DIR}/core/rl/include
    ${PROJECT_SOURCE_DIR}/plugins/algorithms/common ${PROJECT_SOURCE_DIR}/plugins/algorithms/sac
    ${PROJECT_SOURCE_DIR}/plugins/algorithms/td3)
  target_link_libraries(siglab_nn_bench_omp PRIVATE Eigen3::Eigen siglab::sdk nlohmann_json::nlohmann_json
                                                    OpenMP::OpenMP_CXX)
  get_target_property(_opts siglab_nn INTERFACE_COMPILE_OPTIONS)
  if(_opts)
    target_compile_options(siglab_nn_bench_omp PRIVATE ${_opts})
  endif()
  target_compile_definitions(siglab_nn_bench_omp PRIVATE SIGLAB_BENCH_OPENMP)
endif()

# Pendulum learning check without the trainer (loads the pendulum plugin through its C ABI).
if(TARGET siglab_pendulum)
  add_executable(siglab_pendulum_check pendulum_check.cpp)
  target_link_libraries(siglab_pendulum_check PRIVATE siglab_sac_core siglab_td3_core ${CMAKE_DL_LIBS})
  target_compile_definitions(siglab_pendulum_check PRIVATE SIGLAB_PLUGIN_DIR="${SIGLAB_PLUGIN_OUTPUT_DIR}")
  add_dependencies(siglab_pendulum_check siglab_pendulum)
endif()

# GQE, OEFD and CQL update rates (and SAC beside them at the same sizes).
if(TARGET siglab_gqe_core AND TARGET siglab_oefd_core AND TARGET siglab_cql_core)
  add_executable(siglab_algorithms_bench algorithms_bench.cpp)
  target_link_libraries(siglab_algorithms_bench PRIVATE siglab_gqe_core siglab_oefd_core siglab_cql_core siglab_rl)
endif()
