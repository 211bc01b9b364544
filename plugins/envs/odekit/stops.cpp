#include "odekit/stops.hpp"

#include <algorithm>
#include <vector>

namespace odekit {
namespace {

Eigen::Vector3d vec(const dReal* p) { return {p[0], p[1], p[2]}; }

}  // namespace

void add_turn_rate(std::span<const dBodyID> bodies, const Eigen::Vector3d& axis, const Eigen::Vector3d& point,
                   double rate) {
  const Eigen::Vector3d w = axis * rate;
  for (dBodyID b : bodies) {
    const Eigen::Vector3d om = vec(dBodyGetAngularVel(b)) + w;
    const Eigen::Vector3d v = vec(dBodyGetLinearVel(b)) + w.cross(vec(dBodyGetPosition(b)) - point);
    dBodySetAngularVel(b, om.x(), om.y(), om.z());
    dBodySetLinearVel(b, v.x(), v.y(), v.z());
  }
}

void turn_bodies(std::span<const dBodyID> bodies, const Eigen::Vector3d& axis, const Eigen::Vector3d& point,
                 double angle) {
  const Eigen::Quaterniond r(Eigen::AngleAxisd(angle, axis.normalized()));
  for (dBodyID b : bodies) {
    const Eigen::Vector3d p = point + r * (vec(dBodyGetPosition(b)) - point);
    const dReal* q = dBodyGetQuaternion(b);
    const Eigen::Quaterniond n = (r * Eigen::Quaterniond(q[0], q[1], q[2], q[3])).normalized();
    const dQuaternion dq = {n.w(), n.x(), n.y(), n.z()};
    dBodySetPosition(b, p.x(), p.y(), p.z());
    dBodySetQuaternion(b, dq);
  }
}

bool hold_hinge(dJointID hinge, double lo, double hi, std::span<const dBodyID> carried) {
  const double angle = dJointGetHingeAngle(hinge);
  if (angle >= lo && angle <= hi) return false;
  dVector3 a, p;
  dJointGetHingeAxis(hinge, a);
  dJointGetHingeAnchor(hinge, p);
  const Eigen::Vector3d axis = vec(a), anchor = vec(p);
  std::vector<dBodyID> moved{dJointGetBody(hinge, 0)};
  moved.insert(moved.end(), carried.begin(), carried.end());
  const double stop = std::clamp(angle, lo, hi);
  turn_bodies(moved, axis, anchor, stop - angle);
  const double rate = dJointGetHingeAngleRate(hinge);
  if ((angle < lo && rate < 0) || (angle > hi && rate > 0)) add_turn_rate(moved, axis, anchor, -rate);
  return true;
}

bool hold_slider(dJointID slider, double lo, double hi) {
  const double x = dJointGetSliderPosition(slider);
  if (x >= lo && x <= hi) return false;
  dVector3 a;
  dJointGetSliderAxis(slider, a);
  const Eigen::Vector3d axis = vec(a);
  dBodyID b = dJointGetBody(slider, 0);
  const Eigen::Vector3d p = vec(dBodyGetPosition(b)) + axis * (std::clamp(x, lo, hi) - x);
  dBodySetPosition(b, p.x(), p.y(), p.z());
  const double rate = dJointGetSliderPositionRate(slider);
  if ((x < lo && rate < 0) || (x > hi && rate > 0)) {
    const Eigen::Vector3d v = vec(dBodyGetLinearVel(b)) - axis * rate;
    dBodySetLinearVel(b, v.x(), v.y(), v.z());
  }
  return true;
}

}  // namespace odekit
