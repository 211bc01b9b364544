# The Panda arm in odekit (kinematics, controller, ODE arm) and the two arm tasks, Lift and Door.
# The env harness is shared with the ODE tasks' tests.
siglab_portable_floating_point()  # CPU-independent trajectories (root CMakeLists.txt)
set(ARM_TASKS siglab_lift_core siglab_door_core)
siglab_add_test(siglab_arm_test
  SOURCES panda_test.cpp arm_test.cpp arm_env_test.cpp lift_test.cpp door_test.cpp
  LINK siglab_odekit ${ARM_TASKS} Threads::Threads
  LABELS unit)
target_include_directories(siglab_arm_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../ode)
# Seeded success-rate checks (50 episodes per task and policy) and the limits under 10,000 random
# steps per task.
siglab_add_test(siglab_arm_rates_test
  SOURCES rates_test.cpp limits_test.cpp
  LINK ${ARM_TASKS}
  LABELS "unit;slow")
target_include_directories(siglab_arm_rates_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../ode)
