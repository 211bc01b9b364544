// Lift: reset and observation layout, physics (a held cube rises, an open jaw cannot lift it) and
// the golden trajectory (what it shares with Door is in arm_env_test.cpp).
#include "arm_harness.hpp"
#include "lift.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using siglab::envs::Lift;
using siglab::test::CEnv;

using siglab::test::default_context;

namespace {
const siglab_env_api* api() { return siglab::test::env_api<Lift>(); }
}  // namespace

TEST_CASE("lift reset: cube on the table near its centre, TCP above it, obs in the spec's order", "[arm][lift]") {
  Lift env{default_context()};
  std::vector<float> obs(42);
  for (uint64_t seed : {1u, 2u, 3u}) {
    env.reset(seed, obs);
    const odekit::Vec3 h = env.cube_half();
    for (double v : h) {
      CHECK(v >= Lift::kHalfLo);
      CHECK(v <= Lift::kHalfHi);
    }
    CHECK(std::abs(obs[0]) <= Lift::kPlace);
    CHECK(std::abs(obs[1]) <= Lift::kPlace);
    CHECK(obs[2] == Approx(Lift::kTableTop + h[2]));
    // Quaternion (x, y, z, w) of a pure yaw.
    CHECK(obs[3] == Approx(0).margin(1e-6));
    CHECK(obs[4] == Approx(0).margin(1e-6));
    CHECK(obs[3] * obs[3] + obs[4] * obs[4] + obs[5] * obs[5] + obs[6] * obs[6] == Approx(1));
    // TCP - cube, and the TCP itself in the proprio block (offset 10 + 21).
    for (int i = 0; i < 3; ++i) CHECK(obs[7 + i] == Approx(obs[31 + i] - obs[i]).margin(1e-6));
    CHECK(std::hypot(obs[31], obs[32]) < 0.05);
    CHECK(obs[33] == Approx(Lift::kTableTop + Lift::kStartHeight).margin(0.01));
    CHECK(obs[10 + 28] == Approx(0.04));  // fingers open
  }
}

TEST_CASE("lift: the closed gripper holds the cube while lifting, the open one cannot lift it", "[arm][lift][physics]") {
  Lift env{default_context()};
  std::vector<float> obs(42), act(7);
  env.reset(7, obs);
  REQUIRE(siglab::test::run_demonstrator(env, obs, act, 50).success);
  // Keep squeezing and raise the target 10 cm more over 10 steps: the cube follows the TCP.
  odekit::Arm& arm = env.arm();
  const double offset = odekit::position(env.cube().body)[2] - arm.tcp().translation().z();
  const float up[7] = {0, 0, 0.2f, 0, 0, 0, 1};
  for (int t = 0; t < 10; ++t) {
    odekit::apply_arm_action(arm, up, Lift::lift_workspace());
    odekit::run_arm_step(env.world(), arm, 10, 0.005);
  }
  const double z = odekit::position(env.cube().body)[2];
  CHECK(z > Lift::kTableTop + 0.12);
  CHECK(std::abs(z - arm.tcp().translation().z() - offset) < 0.005);

  // Same approach, but the jaw stays open: lifting leaves the cube on the table.
  env.reset(7, obs);
  for (int t = 0; t < 50; ++t) {
    env.demo_act(act);
    act[6] = -1.0f;
    const siglab::sdk::StepResult r = env.step(act, obs);
    REQUIRE(!r.success);
    if (r.truncated) break;
  }
  CHECK(odekit::position(env.cube().body)[2] < Lift::kTableTop + 0.03);
}

TEST_CASE("lift: a cube above the success height that the pads do not hold is no success", "[arm][lift]") {
  // A random arm can flick the cube 4 cm up; only a held cube counts as lifted.
  Lift env{default_context()};
  std::vector<float> obs(42), act(7, 0.0f);
  env.reset(7, obs);
  const odekit::Vec3 c = odekit::position(env.cube().body);
  dBodySetPosition(env.cube().body, c[0] + 0.2, c[1], Lift::kTableTop + 0.1);
  const auto r = env.step(act, obs);
  REQUIRE(odekit::position(env.cube().body)[2] > Lift::kTableTop + Lift::kLiftSuccess);
  CHECK(!r.success);
}

TEST_CASE("lift golden trajectory", "[arm][lift][determinism]") {
  // Changes only on purpose (new dynamics, geometry or RNG use); same build, same machine kind.
  CEnv env(api());
  CHECK(siglab::test::trajectory_hash(env, 2026, 120) == 0x09455325057bdfeaull);
}
