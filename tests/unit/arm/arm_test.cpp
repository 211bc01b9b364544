// The ODE arm: its bodies follow its kinematics, the Cartesian controller tracks commanded moves,
// and no joint ever leaves its range.
#include <odekit/arm_task.hpp>
#include <odekit/stops.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace odekit;

namespace {
constexpr double kDt = 0.005;
constexpr int kSubsteps = 10;
const Workspace kFree{{-1, -1, 0.5}, {1, 1, 1.6}};

panda::Joints start() {
  panda::Joints q;
  for (int i = 0; i < panda::kDof; ++i) q[i] = panda::kStart[i];
  return q;
}

struct Rig {
  World world;
  Arm arm{world, params(), start(), 0.04};
  static ArmParams params() {
    ArmParams p;
    p.base = mount_base({0, 0, 1.0});
    return p;
  }
};
}  // namespace

TEST_CASE("the arm's bodies sit on its FK frames and its hinges read the joint angles", "[arm][ode]") {
  Rig rig;
  siglab::sdk::Rng rng(3);
  const panda::Joints q = sample_start_posture(rng);
  rig.arm.place(q, 0.01);
  CHECK((rig.arm.q() - q).norm() < 1e-9);
  const panda::Frames f = panda::forward(q);
  for (int i = 0; i < panda::kDof; ++i) {
    const Vec3 p = position(rig.arm.link(i));
    const Eigen::Vector3d want = rig.arm.base() + f[i].translation();
    CHECK((Eigen::Vector3d(p[0], p[1], p[2]) - want).norm() < 1e-9);
  }
  CHECK(rig.arm.finger(0) == Approx(0.01));
  CHECK(rig.arm.finger(1) == Approx(0.01));
  CHECK(rig.arm.tcp().translation().isApprox(Eigen::Vector3d(0, 0, 1.0), 0.05));
}

TEST_CASE("a commanded 5 cm move is reached within 5 mm in three control steps", "[arm][controller]") {
  for (int axis = 0; axis < 3; ++axis) {
    Rig rig;
    const Eigen::Isometry3d t0 = rig.arm.tcp();
    float act[7] = {0, 0, 0, 0, 0, 0, 0};
    act[axis] = 1.0f;
    apply_arm_action(rig.arm, act, kFree);
    run_arm_step(rig.world, rig.arm, kSubsteps, kDt);
    act[axis] = 0.0f;
    for (int s = 0; s < 2; ++s) {
      apply_arm_action(rig.arm, act, kFree);
      run_arm_step(rig.world, rig.arm, kSubsteps, kDt);
    }
    Eigen::Vector3d want = t0.translation();
    want[axis] += kArmMoveScale;
    const Eigen::Isometry3d t = rig.arm.tcp();
    INFO("axis " << axis << " at " << t.translation().transpose());
    CHECK((t.translation() - want).norm() < 0.005);
    CHECK(Eigen::AngleAxisd(t.linear() * t0.linear().transpose()).angle() < 0.02);
  }
}

TEST_CASE("a commanded 0.5 rad turn is reached within 0.03 rad in six control steps", "[arm][controller]") {
  // Joint 7 turns at most 2.61 rad/s, 0.13 rad per control step: the turn takes four steps.
  Rig rig;
  const Eigen::Isometry3d t0 = rig.arm.tcp();
  float act[7] = {0, 0, 0, 0, 0, 1.0f, 0};
  apply_arm_action(rig.arm, act, kFree);
  act[5] = 0;
  for (int s = 0; s < 6; ++s) {
    run_arm_step(rig.world, rig.arm, kSubsteps, kDt);
    apply_arm_action(rig.arm, act, kFree);
  }
  const Eigen::Isometry3d t = rig.arm.tcp();
  CHECK(Eigen::AngleAxisd(t.linear() * t0.linear().transpose()).angle() == Approx(0.5).margin(0.03));
  CHECK((t.translation() - t0.translation()).norm() < 0.005);
}

TEST_CASE("random actions never drive a joint past its limits or speed limit", "[arm][controller]") {
  Rig rig;
  siglab::sdk::Rng rng(11);
  float act[7];
  double worst = 0, fastest = 0;
  for (int s = 0; s < 300; ++s) {
    for (float& a : act) a = static_cast<float>(rng.uniform(-1.0, 1.0));
    apply_arm_action(rig.arm, act, kFree);
    for (int k = 0; k < kSubsteps; ++k) {
      rig.arm.drive(kDt);
      rig.world.step(kDt);
      const panda::Joints q = rig.arm.q(), v = rig.arm.qd();
      for (int i = 0; i < panda::kDof; ++i) {
        worst = std::max({worst, panda::kLower[i] - q[i], q[i] - panda::kUpper[i]});
        fastest = std::max(fastest, std::abs(v[i]) - panda::kMaxSpeed[i]);
      }
    }
  }
  CHECK(worst <= 0.0);
  CHECK(fastest <= 0.01);  // the motors track the commanded speeds up to the joints' softness (CFM)
  REQUIRE(rig.arm.finite());
}

TEST_CASE("the proprio observation follows the spec's layout", "[arm][obs]") {
  Rig rig;
  float obs[32];
  rig.arm.write_proprio(obs);
  const panda::Joints q = rig.arm.q();
  for (int i = 0; i < 7; ++i) {
    CHECK(obs[i] == Approx(std::cos(q[i])));
    CHECK(obs[7 + i] == Approx(std::sin(q[i])));
    CHECK(obs[14 + i] == Approx(0).margin(1e-9));
  }
  const Eigen::Isometry3d t = rig.arm.tcp();
  for (int i = 0; i < 3; ++i) CHECK(obs[21 + i] == Approx(t.translation()[i]));
  const Eigen::Quaterniond r(t.linear());
  CHECK(std::abs(obs[24] * r.x() + obs[25] * r.y() + obs[26] * r.z() + obs[27] * r.w()) == Approx(1.0));
  CHECK(obs[28] == Approx(0.04));
  CHECK(obs[29] == Approx(0.04));
}

TEST_CASE("a hinge or slider pushed past its stop is put back on it, its outward rate removed", "[arm][stops]") {
  World world;
  dBodyID a = dBodyCreate(world.id()), b = dBodyCreate(world.id());
  dMass m;
  dMassSetBoxTotal(&m, 0.1, 0.1, 0.02, 0.02);
  dBodySetMass(a, &m);
  dBodySetMass(b, &m);
  dBodySetPosition(a, 0.05, 0, 0);
  dBodySetPosition(b, 0, 0, 1);
  dJointID hinge = dJointCreateHinge(world.id(), nullptr);
  dJointAttach(hinge, a, nullptr);
  dJointSetHingeAnchor(hinge, 0, 0, 0);
  dJointSetHingeAxis(hinge, 0, 1, 0);
  dJointID slider = dJointCreateSlider(world.id(), nullptr);
  dJointAttach(slider, b, nullptr);
  dJointSetSliderAxis(slider, 1, 0, 0);
  // Within the stops nothing changes.
  CHECK(!hold_hinge(hinge, -0.5, 0.5));
  CHECK(!hold_slider(slider, -0.01, 0.01));
  // 0.2 rad past the upper stop, turning further out; 3 cm past the lower one, sliding out.
  const dBodyID turned[] = {a};
  turn_bodies(turned, {0, 1, 0}, {0, 0, 0}, 0.7);
  add_turn_rate(turned, {0, 1, 0}, {0, 0, 0}, 2.0);
  dBodySetPosition(b, -0.04, 0, 1);
  dBodySetLinearVel(b, -1.0, 0, 0);
  REQUIRE(dJointGetHingeAngle(hinge) == Approx(0.7));
  REQUIRE(dJointGetHingeAngleRate(hinge) == Approx(2.0));
  CHECK(hold_hinge(hinge, -0.5, 0.5));
  CHECK(hold_slider(slider, -0.01, 0.01));
  CHECK(dJointGetHingeAngle(hinge) == Approx(0.5));
  CHECK(dJointGetHingeAngleRate(hinge) == Approx(0).margin(1e-12));
  CHECK(dJointGetSliderPosition(slider) == Approx(-0.01));
  CHECK(dJointGetSliderPositionRate(slider) == Approx(0).margin(1e-12));
  // The body stays on its hinge: its centre 5 cm from the axis, its velocity a pure turn.
  const Vec3 p = position(a);
  CHECK(std::hypot(p[0], p[2]) == Approx(0.05));
  CHECK(p[1] == Approx(0).margin(1e-12));
}
