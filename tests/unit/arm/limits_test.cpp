// The arm tasks under 10,000 uniform random steps each: every documented limit holds within its
// stated tolerance, and a random Lift success is a grasp. Joint range and speed, finger travel and
// Door's handle and hinge stops are projected back after every physics step (odekit/stops.hpp):
// they hold to rounding. The TCP tracks a target kept in the workspace box, but under contact or
// at the edge of its reach it can lag: 4 cm. The hand and pads meet the table as contacts do,
// which sink in by up to the speed times the 5 ms step plus the contact's give: 1 cm.
#include "arm_harness.hpp"
#include "door.hpp"
#include "lift.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

using siglab::envs::Door;
using siglab::envs::Lift;
using siglab::test::default_context;

namespace {

constexpr int kSteps = 10000;
constexpr double kExact = 1e-6;   // projected limits [rad, m, fraction of the speed limit]
constexpr double kTcpLag = 0.04;  // TCP outside the workspace box [m]
constexpr double kSink = 0.01;    // hand or pad below the table top [m]

// The worst excursion past each limit seen so far (0 while within it), in the limit's unit.
struct Excess {
  double joint = 0, speed = 0, finger = 0, tcp = 0;
  static void add(double& worst, double v) { worst = std::max(worst, v); }
};

// Checks the arm after a step: joint range [rad], joint speed [fraction of its limit], finger
// opening [m], TCP distance outside the workspace box [m].
void measure_arm(const odekit::Arm& arm, const odekit::Workspace& ws, Excess& e) {
  namespace panda = odekit::panda;
  const panda::Joints q = arm.q(), v = arm.qd();
  for (int i = 0; i < panda::kDof; ++i) {
    e.add(e.joint, std::max(panda::kLower[i] - q[i], q[i] - panda::kUpper[i]));
    e.add(e.speed, std::abs(v[i]) / panda::kMaxSpeed[i] - 1.0);
  }
  for (int i = 0; i < 2; ++i) e.add(e.finger, std::max(-arm.finger(i), arm.finger(i) - panda::kFingerTravel));
  const Eigen::Vector3d p = arm.tcp().translation();
  for (int i = 0; i < 3; ++i) e.add(e.tcp, std::max(ws.lo[i] - p[i], p[i] - ws.hi[i]));
}

// Lowest point of a box geom (its axis-aligned bounding box is exact at the bottom vertex).
double lowest(dGeomID g) {
  dReal aabb[6];
  dGeomGetAABB(g, aabb);
  return aabb[4];
}

template <class Task>
void random_episodes(Task& env, uint64_t seed, const std::function<void(const siglab::sdk::StepResult&)>& after) {
  std::vector<float> obs(env.spec().obs_dim), act(7);
  siglab::sdk::Rng rng(seed);
  env.reset(seed, obs);
  for (int t = 0; t < kSteps; ++t) {
    for (float& a : act) a = static_cast<float>(rng.uniform(-1.0, 1.0));
    const siglab::sdk::StepResult r = env.step(act, obs);
    after(r);
    if (r.terminated || r.truncated) env.reset(seed + 1 + t, obs);
  }
}

}  // namespace

TEST_CASE("lift under random play: limits hold, the hand stays above the table, successes are grasps",
          "[arm][lift][limits][slow]") {
  Lift env{default_context()};
  Excess e;
  double below_table = 0;
  int successes = 0, grasps = 0;
  random_episodes(env, 5, [&](const siglab::sdk::StepResult& r) {
    odekit::Arm& arm = env.arm();
    measure_arm(arm, Lift::lift_workspace(), e);
    const dGeomID parts[] = {arm.hand_geom(), dBodyGetFirstGeom(arm.finger_body(0)), dBodyGetFirstGeom(arm.finger_body(1))};
    for (dGeomID g : parts) e.add(below_table, Lift::kTableTop - lowest(g));
    if (r.success) {
      // Held: the cube's centre between the pads, within 2 cm of the TCP.
      ++successes;
      const odekit::Vec3 c = odekit::position(env.cube().body);
      if ((Eigen::Vector3d(c[0], c[1], c[2]) - arm.tcp().translation()).norm() < 0.02) ++grasps;
    }
  });
  WARN("lift: joint " << e.joint << " rad, speed " << e.speed << ", finger " << e.finger << " m, tcp " << e.tcp
                      << " m, below table " << below_table << " m, successes " << successes << ", grasps " << grasps);
  CHECK(e.joint <= kExact);
  CHECK(e.speed <= kExact);
  CHECK(e.finger <= kExact);
  CHECK(e.tcp <= kTcpLag);
  CHECK(below_table <= kSink);
  CHECK(grasps == successes);
}

TEST_CASE("door under random play: limits hold, the handle and hinge stay within their stops",
          "[arm][door][limits][slow]") {
  Door env{default_context()};
  Excess e;
  double handle = 0, hinge = 0;
  random_episodes(env, 5, [&](const siglab::sdk::StepResult&) {
    measure_arm(env.arm(), Door::door_workspace(), e);
    e.add(handle, std::max(-env.handle_angle(), env.handle_angle() - Door::kHandleMax));
    e.add(hinge, std::max(-env.hinge_angle(), env.hinge_angle() - Door::kHingeMax));
  });
  WARN("door: joint " << e.joint << " rad, speed " << e.speed << ", finger " << e.finger << " m, tcp " << e.tcp
                      << " m, handle " << handle << " rad, hinge " << hinge << " rad");
  CHECK(e.joint <= kExact);
  CHECK(e.speed <= kExact);
  CHECK(e.finger <= kExact);
  CHECK(e.tcp <= kTcpLag);
  CHECK(handle <= kExact);
  CHECK(hinge <= kExact);
}
