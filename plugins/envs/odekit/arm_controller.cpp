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

namespace {

using Rows3 = Eigen::Matrix<double, 3, panda::kDof>;
using Square = Eigen::Matrix<double, panda::kDof, panda::kDof>;

// Damped least-squares inverse of a 3 x 7 block: A^T (A A^T + lambda^2 I)^-1.
Eigen::Matrix<double, panda::kDof, 3> dls(const Rows3& a, double damping) {
  const Eigen::Matrix3d aat = a * a.transpose() + damping * damping * Eigen::Matrix3d::Identity();
  return a.transpose() * aat.ldlt().solve(Eigen::Matrix3d::Identity());
}

// Joint speeds for twist v with the joints outside `free` held at `fixed`: position first, the
// orientation in what the position leaves free, the posture pull in what both leave free.
panda::Joints prioritised(const panda::Jacobian& j, const Eigen::Matrix<double, 6, 1>& v, const panda::Joints& pull,
                          const panda::Joints& free, const panda::Joints& fixed, double damping) {
  const Square mask = free.asDiagonal();
  const Rows3 jp = j.topRows<3>() * mask, jo = j.bottomRows<3>() * mask;
  const Eigen::Matrix<double, 6, 1> rest = v - j * fixed;
  const auto jp_inv = dls(jp, damping);
  const panda::Joints q1 = jp_inv * rest.head<3>();
  const Square np = Square::Identity() - jp_inv * jp;
  const Rows3 jon = jo * np;
  const panda::Joints q2 = q1 + np * (dls(jon, damping) * (rest.tail<3>() - jo * q1));
  // What neither task uses: the null space of the stacked Jacobian.
  panda::Jacobian js;
  js << jp, jo;
  const Eigen::Matrix<double, 6, 6> jjt = js * js.transpose() + damping * damping * Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::Matrix<double, panda::kDof, 6> js_inv = js.transpose() * jjt.ldlt().solve(Eigen::Matrix<double, 6, 6>::Identity());
  const panda::Joints p = mask * pull;
  return fixed + q2 + (p - js_inv * (js * p));
}

}  // namespace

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
  // A joint the solution would drive past its range this substep is held at the speed that stops
  // it at the margin, and the rest re-solved without it (at most once per joint): the other
  // joints then make up for it, so the TCP still tracks its position (the orientation yields
  // first) instead of drifting off wherever the clipped joint leaves it.
  const panda::Joints pull = p.null_gain * (rest - q);
  panda::Joints free = panda::Joints::Ones(), fixed = panda::Joints::Zero(), qd;
  for (int pass = 0; pass <= panda::kDof; ++pass) {
    qd = prioritised(j, v, pull, free, fixed, p.damping);
    bool clipped = false;
    for (int i = 0; i < panda::kDof; ++i) {
      const double lo = (panda::kLower[i] + p.limit_margin - q[i]) / dt;
      const double hi = (panda::kUpper[i] - p.limit_margin - q[i]) / dt;
      if (free[i] == 0 || (qd[i] >= std::min(lo, hi) && qd[i] <= std::max(lo, hi))) continue;
      free[i] = 0;
      fixed[i] = std::clamp(qd[i], std::min(lo, hi), std::max(lo, hi));
      clipped = true;
    }
    if (!clipped) break;
  }
  return limit_joint_velocities(q, qd, p.limit_margin, dt);
}
}  // namespace odekit
