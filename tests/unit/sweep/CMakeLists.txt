# core/sweep: expansion and keys, the manifest, the Slurm script text, progress lines.
siglab_add_test(sweep_unit_tests
  SOURCES sweep_file_test.cpp manifest_test.cpp slurm_script_test.cpp local_runner_test.cpp paper_configs_test.cpp
          cost_estimate_test.cpp
  LINK siglab_sweep
  LABELS unit)

# The paper sweeps against the built-in plugins' config readers.
siglab_add_test(paper_sweeps_plugins_test
  SOURCES paper_sweeps_plugins_test.cpp
  LINK siglab_sweep siglab_gqe_core siglab_oefd_core siglab_cql_core siglab_sig_core
  LABELS unit)
