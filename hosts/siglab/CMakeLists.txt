# The siglab command line: plugins, run, query, demo, render, report (and more as the issues add them).
# build_info.cpp is regenerated on every build so the recorded git revision is never stale.
add_custom_target(siglab_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildInfo.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_executable(siglab main.cpp cli_common.cpp cmd_plugins.cpp cmd_run.cpp run_signals.cpp cmd_query.cpp cmd_demo.cpp cmd_render.cpp
               scene_svg.cpp cmd_merge.cpp cmd_sweep.cpp cmd_sweep_run.cpp cmd_sweep_slurm.cpp cmd_report.cpp progress.cpp
               sweep_estimate.cpp
               ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_dependencies(siglab siglab_build_info)
target_link_libraries(siglab PRIVATE siglab_sweep siglab_report siglab_run siglab_db siglab_plugin CLI11::CLI11 SQLite::SQLite3)
target_compile_definitions(siglab PRIVATE SIGLAB_PLUGIN_SUBDIR="${SIGLAB_PLUGIN_SUBDIR}")
install(TARGETS siglab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
