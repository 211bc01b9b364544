# The siglab command line: plugins, run, query, demo, render, report (and more as the issues add them).
# build_info.cpp is regenerated on every build so the recorded git revision is never stale.
# The flags recorded are those every C++ file of the project gets: CMAKE_CXX_FLAGS, the build
# type's, and the top directory's compile options (-Wall -Wextra -O3 and -march=native with
# SIGLAB_NATIVE). The env plugins drop -march=native (siglab_portable_floating_point).
get_directory_property(_siglab_top_options DIRECTORY ${PROJECT_SOURCE_DIR} COMPILE_OPTIONS)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _siglab_build_type_upper)
string(JOIN " " _siglab_flags ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_siglab_build_type_upper}} ${_siglab_top_options})
string(STRIP "${_siglab_flags}" _siglab_flags)
# What -march=native meant on the build machine (GCC and Clang say with -Q --help=target).
set(_siglab_march "")
if(SIGLAB_NATIVE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -Q --help=target OUTPUT_VARIABLE _siglab_target_help
                  ERROR_QUIET RESULT_VARIABLE _siglab_target_rc)
  if(_siglab_target_rc EQUAL 0 AND _siglab_target_help MATCHES "-march=[ \t]+([A-Za-z0-9_.-]+)")
    set(_siglab_march "${CMAKE_MATCH_1}")
  endif()
endif()
add_custom_target(siglab_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp
          -DVERSION=${PROJECT_VERSION} "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} "-DFLAGS=${_siglab_flags}" -DNATIVE=${SIGLAB_NATIVE} -DMARCH=${_siglab_march}
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildInfo.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp VERBATIM)
add_executable(siglab main.cpp cli_common.cpp cmd_plugins.cpp cmd_run.cpp run_signals.cpp cmd_query.cpp cmd_demo.cpp cmd_render.cpp
               scene_svg.cpp cmd_merge.cpp cmd_sweep.cpp cmd_sweep_run.cpp cmd_sweep_slurm.cpp cmd_report.cpp progress.cpp platform_info.cpp
               sweep_estimate.cpp
               ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_dependencies(siglab siglab_build_info)
target_link_libraries(siglab PRIVATE siglab_sweep siglab_report siglab_run siglab_db siglab_plugin CLI11::CLI11 SQLite::SQLite3)
# build_info.cpp, generated in the build tree, includes cli_common.hpp for the declarations.
target_include_directories(siglab PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(siglab PRIVATE SIGLAB_PLUGIN_SUBDIR="${SIGLAB_PLUGIN_SUBDIR}")
install(TARGETS siglab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
