# End-to-end: siglab runs SAC + MBPO on Navigation; the database is read back with SQL.
siglab_add_test(e2e_mbpo_test SOURCES mbpo_run_test.cpp LABELS e2e TIMEOUT 600)
target_link_libraries(e2e_mbpo_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(e2e_mbpo_test siglab siglab_mbpo siglab_navigation siglab_sac)
