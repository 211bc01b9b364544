# Unit tests of the SIG generator's classes (siglab_sig_core, linked as a static library).
siglab_add_test(siglab_sig_test
  SOURCES ssg_test.cpp reward_filter_test.cpp reward_model_test.cpp sii_test.cpp imagination_test.cpp sig_test.cpp
          ssg_golden_test.cpp
  LINK siglab_sig_core siglab_rl  # rl: the golden test's batch is an rl::BatchStorage
  LABELS unit)

# SIM learning real dynamics: loads the env plugins (dlopen), a few seconds per task.
siglab_add_test(siglab_sig_learn_test
  SOURCES sim_learns_test.cpp
  LINK siglab_sig_core ${CMAKE_DL_LIBS}
  LABELS "unit;slow")
add_dependencies(siglab_sig_learn_test siglab_navigation siglab_pendulum)
