# The Panda arm in odekit (kinematics, controller, ODE arm) and the two arm tasks, Lift and Door.
set(ARM_TASKS)
siglab_add_test(siglab_arm_test
  SOURCES panda_test.cpp arm_test.cpp
  LINK siglab_odekit ${ARM_TASKS}
  LABELS unit)
