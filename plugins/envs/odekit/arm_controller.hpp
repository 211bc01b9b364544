// odekit: the arm's Cartesian controller (no ODE). Each physics substep it turns the error between
// the TCP pose and its target into joint velocities by damped least squares on the geometric
// Jacobian, with priorities (the TCP position, then its orientation, then a pull toward a rest
// posture in the motion both leave free), and keeps every joint inside its speed limit and, over
// the substep, inside its position limits (a joint that would leave its range is held and the
// others re-solved without it, so the TCP keeps tracking). ODE's hinge motors
// then track these velocities (dParamVel; the servo idiom Kp * (q_target - q) with
// q_target = q + qdot * dt and Kp = 1 / dt).
#pragma once

#include "odekit/panda.hpp"

namespace odekit {

struct ArmControllerParams {
  double kp_pos = 40.0;        // TCP speed per metre of position error [1/s]
  double kp_rot = 40.0;        // TCP turn rate per radian of orientation error [1/s]
  double max_lin = 1.0;        // TCP speed cap [m/s]
  double max_ang = 4.0;        // TCP turn rate cap [rad/s]
  double damping = 0.05;       // DLS lambda: bounds joint speeds near singularities
  double null_gain = 2.0;      // null-space pull toward the rest posture [1/s]
  double limit_margin = 0.02;  // joints stop this far inside their position limits [rad]
};

// Position (3) and orientation (3, axis-angle, target * current^-1) error of a pose, base frame.
Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& current, const Eigen::Isometry3d& target);

// Joint velocities [rad/s] for the next substep of dt seconds, toward `target` (base frame).
panda::Joints arm_joint_velocities(const ArmControllerParams& p, const panda::Joints& q,
                                   const Eigen::Isometry3d& target, const panda::Joints& rest, double dt);

// Clamps joint velocities so every joint respects its speed limit (the whole vector is scaled, so
// the TCP keeps its direction) and stays limit_margin inside its range after dt.
panda::Joints limit_joint_velocities(const panda::Joints& q, panda::Joints qd, double limit_margin, double dt);

}  // namespace odekit
