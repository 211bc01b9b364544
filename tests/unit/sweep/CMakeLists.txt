# core/sweep: expansion and keys, the manifest, the Slurm script text, progress lines.
siglab_add_test(sweep_unit_tests
  SOURCES sweep_file_test.cpp manifest_test.cpp slurm_script_test.cpp local_runner_test.cpp paper_configs_test.cpp
  LINK siglab_sweep
  LABELS unit)
