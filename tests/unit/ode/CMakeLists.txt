# The ODE toolkit and the three ODE tasks, tested through the C table the host calls
# (siglab::sdk::detail::env_table) and, for physics checks, through the task classes.
siglab_portable_floating_point()  # CPU-independent trajectories (root CMakeLists.txt)
set(ODE_TASKS siglab_navigation_core siglab_extraction_core siglab_push_core)
siglab_add_test(siglab_ode_test
  SOURCES odekit_test.cpp navigation_test.cpp extraction_test.cpp push_test.cpp env_abi_test.cpp scene_test.cpp
  LINK ${ODE_TASKS} Threads::Threads
  LABELS unit)
# Seeded success-rate checks: 100 episodes from each of two seed ranges per task and policy.
siglab_add_test(siglab_ode_rates_test
  SOURCES demonstrator_test.cpp
  LINK ${ODE_TASKS}
  LABELS "unit;slow")
# Push and Extraction under 10,000 random steps each: contacts, block speeds, palm and finger limits.
siglab_add_test(siglab_ode_limits_test
  SOURCES tabletop_limits_test.cpp
  LINK siglab_extraction_core siglab_push_core
  LABELS "unit;slow")
