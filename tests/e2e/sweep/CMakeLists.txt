# End-to-end sweeps: expand, local workers (a failing and a killed cell, reruns), merge; and a
# real one-node Slurm cluster on localhost (label slurm; skipped when Slurm is not installed).
siglab_add_test(sweep_e2e_test
  SOURCES sweep_expand_test.cpp sweep_local_test.cpp merge_cli_test.cpp
  LABELS e2e TIMEOUT 600)
target_link_libraries(sweep_e2e_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(sweep_e2e_test siglab siglab_pendulum siglab_random siglab_sac fixture_failing)
siglab_add_test(sweep_resume_test SOURCES sweep_resume_test.cpp LABELS e2e TIMEOUT 600)
target_link_libraries(sweep_resume_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(sweep_resume_test siglab siglab_navigation siglab_sac siglab_sig)
# One label only: siglab_add_test passes LABELS through catch_discover_tests, which splits a list.
siglab_add_test(sweep_slurm_test SOURCES sweep_slurm_test.cpp LABELS slurm TIMEOUT 300)
target_link_libraries(sweep_slurm_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(sweep_slurm_test siglab siglab_pendulum siglab_random fixture_failing)
