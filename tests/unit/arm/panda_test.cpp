// The Panda's forward kinematics against known poses, its Jacobian against finite differences.
#include <odekit/panda.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace odekit;

namespace {
panda::Joints start() {
  panda::Joints q;
  for (int i = 0; i < panda::kDof; ++i) q[i] = panda::kStart[i];
  return q;
}
}  // namespace

TEST_CASE("FK at all zeros: flange at (0.088, 0, 0.926) pointing down", "[arm][fk]") {
  // Zero posture (Franka docs): the links stand straight, joint 7's offset a = 0.088 sticks out
  // along x, and the flange points down: 0.333 + 0.316 + 0.384 - 0.107 = 0.926 m.
  const panda::Frames f = panda::forward(panda::Joints::Zero());
  const Eigen::Isometry3d flange = f[6] * Eigen::Translation3d(0, 0, panda::kFlange);
  CHECK(flange.translation().isApprox(Eigen::Vector3d(0.088, 0, 0.926), 1e-12));
  CHECK(flange.linear().col(2).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
  // Frames 1..4 on the base's z axis at 0.333 and 0.649 m; frame 4 offset 0.0825 along x.
  CHECK(f[0].translation().isApprox(Eigen::Vector3d(0, 0, 0.333)));
  CHECK(f[2].translation().isApprox(Eigen::Vector3d(0, 0, 0.649)));
  CHECK(f[3].translation().isApprox(Eigen::Vector3d(0.0825, 0, 0.649)));
  // The TCP is 0.1034 m below the flange, the hand turned -pi/4 about the flange's axis.
  CHECK(f[8].translation().isApprox(Eigen::Vector3d(0.088, 0, 0.926 - panda::kTcp), 1e-12));
  const Eigen::Vector3d hx = f[7].linear().col(0), fx = flange.linear().col(0);
  CHECK(hx.dot(fx) == Approx(std::cos(panda::kHandYaw)));
}

TEST_CASE("FK at the start posture: the hand points down in front of the base", "[arm][fk]") {
  const Eigen::Isometry3d t = panda::tcp(start());
  // The arm stays in its x-z plane (joints 1, 3, 5 at 0); the TCP is 0.458 m ahead of the base and
  // 0.092 m above it; joint 6 at pi - 0.2 tilts the hand's axis 0.127 rad (7.3 deg) off vertical.
  INFO(t.translation().transpose());
  CHECK(t.translation().isApprox(Eigen::Vector3d(0.458107, 0, 0.0922), 1e-4));
  CHECK(std::acos(-t.linear().col(2).z()) == Approx(0.1271).margin(1e-3));
  CHECK(t.linear().col(2).y() == Approx(0).margin(1e-12));
  // The fingers (hand y) close along the world's y axis.
  CHECK(std::abs(t.linear().col(1).y()) == Approx(1.0));
}

TEST_CASE("the Jacobian matches finite differences of FK", "[arm][jacobian]") {
  const panda::Joints poses[] = {start(), panda::Joints::Zero(), panda::Joints::Constant(0.3)};
  for (const panda::Joints& q : poses) {
    const panda::Jacobian j = panda::jacobian(panda::forward(q));
    const double h = 1e-6;
    for (int i = 0; i < panda::kDof; ++i) {
      panda::Joints qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d tp = panda::tcp(qp), tm = panda::tcp(qm);
      const Eigen::Vector3d v = (tp.translation() - tm.translation()) / (2 * h);
      const Eigen::AngleAxisd r(tp.linear() * tm.linear().transpose());
      const Eigen::Vector3d w = r.angle() * r.axis() / (2 * h);
      INFO("joint " << i);
      CHECK((v - j.block<3, 1>(0, i)).norm() < 1e-6);
      CHECK((w - j.block<3, 1>(3, i)).norm() < 1e-6);
    }
  }
}
