# End-to-end: the siglab executable run as a user would, its database read back with SQL.
siglab_add_test(e2e_test
  SOURCES host_runs_test.cpp bad_config_test.cpp run_lifecycle_test.cpp cli_commands_test.cpp hostile_input_test.cpp
          switch_back_test.cpp
  LABELS e2e TIMEOUT 600)
target_link_libraries(e2e_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(e2e_test siglab siglab_pendulum siglab_random siglab_navigation siglab_extraction siglab_push siglab_lift siglab_door fixture_failing fixture_abi_too_new)
siglab_add_test(algorithms_smoke_test SOURCES algorithms_smoke_test.cpp LABELS e2e TIMEOUT 600)
add_dependencies(algorithms_smoke_test siglab siglab_sac siglab_td3 siglab_gqe siglab_oefd siglab_cql siglab_navigation
                 siglab_extraction siglab_push siglab_lift siglab_door)
siglab_add_test(out_of_tree_plugin_test SOURCES out_of_tree_plugin_test.cpp LABELS e2e TIMEOUT 600)
add_dependencies(out_of_tree_plugin_test siglab siglab_pendulum siglab_random)
target_compile_definitions(out_of_tree_plugin_test PRIVATE SIGLAB_TEST_CMAKE="${CMAKE_COMMAND}")
siglab_add_test(learning_test SOURCES learning_test.cpp LABELS "e2e;slow" TIMEOUT 900)
add_dependencies(learning_test siglab siglab_pendulum siglab_sac siglab_td3)
siglab_add_test(resume_test SOURCES resume_test.cpp LABELS e2e TIMEOUT 600)
add_dependencies(resume_test siglab siglab_pendulum siglab_random siglab_navigation siglab_sac siglab_gqe siglab_sig siglab_mbpo)

# The fault-injecting SQLite VFS, preloaded into the host by the storage-fault test.
add_library(siglab_sqlite_fault_vfs MODULE ${PROJECT_SOURCE_DIR}/tests/support/sqlite_fault_vfs.c)
target_link_libraries(siglab_sqlite_fault_vfs PRIVATE SQLite::SQLite3)
siglab_add_test(storage_faults_test SOURCES faults/storage_faults_test.cpp LABELS e2e TIMEOUT 900)
target_compile_definitions(storage_faults_test PRIVATE SIGLAB_TEST_FAULT_VFS="$<TARGET_FILE:siglab_sqlite_fault_vfs>")
add_dependencies(storage_faults_test siglab siglab_pendulum siglab_random siglab_sqlite_fault_vfs)
siglab_add_test(abi13_test SOURCES abi13_test.cpp LABELS e2e TIMEOUT 600)
add_dependencies(abi13_test siglab siglab_pendulum fixture_abi13 fixture_gen_v11)
