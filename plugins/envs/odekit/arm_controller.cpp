#include "odekit/arm_controller.hpp"

#include <algorithm>
#include <cmath>

namespace odekit {

Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& current, const Eigen::Isometry3d& target) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd r(target.linear() * current.linear().transpose());
  e.tail<3>() = r.angle() * r.axis();
  return e;
}

panda::Joints limit_joint_velocities(const panda::Joints& q, panda::Joints qd, double limit_margin, double dt) {
  double scale = 1.0;
  for (int i = 0; i < panda::kDof; ++i)
    if (std::abs(qd[i]) > panda::kMaxSpeed[i]) scale = std::min(scale, panda::kMaxSpeed[i] / std::abs(qd[i]));
  qd *= scale;
  for (int i = 0; i < panda::kDof; ++i) {
    const double lo = (panda::kLower[i] + limit_margin - q[i]) / dt;
    const double hi = (panda::kUpper[i] - limit_margin - q[i]) / dt;
    qd[i] = std::clamp(std::clamp(qd[i], std::min(lo, hi), std::max(lo, hi)), -panda::kMaxSpeed[i],
                       panda::kMaxSpeed[i]);
  }
  return qd;
}

panda::Joints arm_joint_velocities(const ArmControllerParams& p, const panda::Joints& q,
                                   const Eigen::Isometry3d& target, const panda::Joints& rest, double dt) {
  const panda::Frames frames = panda::forward(q);
  const panda::Jacobian j = panda::jacobian(frames);
  const Eigen::Matrix<double, 6, 1> e = pose_error(frames[panda::kDof + 1], target);
  // Desired TCP twist: proportional to the error, each half capped (a far target does not fling the arm).
  Eigen::Matrix<double, 6, 1> v;
  v.head<3>() = p.kp_pos * e.head<3>();
  v.tail<3>() = p.kp_rot * e.tail<3>();
  if (const double n = v.head<3>().norm(); n > p.max_lin) v.head<3>() *= p.max_lin / n;
  if (const double n = v.tail<3>().norm(); n > p.max_ang) v.tail<3>() *= p.max_ang / n;
  // Damped least squares: qd = J^T (J J^T + lambda^2 I)^-1 v; its projector J^+ J filters the
  // posture pull to motions that do not move the TCP.
  const Eigen::Matrix<double, 6, 6> jjt = j * j.transpose() + p.damping * p.damping * Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(jjt);
  const Eigen::Matrix<double, panda::kDof, 6> pinv = j.transpose() * solver.solve(Eigen::Matrix<double, 6, 6>::Identity());
  const panda::Joints pull = p.null_gain * (rest - q);
  const panda::Joints qd = pinv * v + (pull - pinv * (j * pull));
  return limit_joint_velocities(q, qd, p.limit_margin, dt);
}

}  // namespace odekit
