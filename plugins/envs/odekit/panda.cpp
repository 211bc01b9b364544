#include "odekit/panda.hpp"

namespace odekit::panda {

Eigen::Isometry3d link_transform(const Dh& dh, double q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(dh.alpha, Eigen::Vector3d::UnitX()));
  t.translate(Eigen::Vector3d(dh.a, 0, 0));
  t.rotate(Eigen::AngleAxisd(q, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(0, 0, dh.d));
  return t;
}

Frames forward(const Joints& q) {
  Frames f;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kDof; ++i) {
    t = t * link_transform(kDh[i], q[i]);
    f[i] = t;
  }
  Eigen::Isometry3d hand = t;
  hand.translate(Eigen::Vector3d(0, 0, kFlange));
  hand.rotate(Eigen::AngleAxisd(kHandYaw, Eigen::Vector3d::UnitZ()));
  f[kDof] = hand;
  f[kDof + 1] = hand * Eigen::Translation3d(0, 0, kTcp);
  return f;
}

Eigen::Isometry3d tcp(const Joints& q) { return forward(q)[kDof + 1]; }

Jacobian jacobian(const Frames& frames) {
  // Joint i turns about frame i's z through frame i's origin: column i = [z x (p_tcp - o); z].
  Jacobian j;
  const Eigen::Vector3d p = frames[kDof + 1].translation();
  for (int i = 0; i < kDof; ++i) {
    const Eigen::Vector3d z = frames[i].linear().col(2);
    j.block<3, 1>(0, i) = z.cross(p - frames[i].translation());
    j.block<3, 1>(3, i) = z;
  }
  return j;
}

}  // namespace odekit::panda
