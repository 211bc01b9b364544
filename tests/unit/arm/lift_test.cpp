// Lift: spec, observation layout, physics (a held cube rises, an open jaw cannot lift it),
// determinism and bad input.
#include "arm_harness.hpp"
#include "lift.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using siglab::envs::Lift;
using siglab::test::CEnv;

using siglab::test::default_context;

namespace {
const siglab_env_api* api() { return siglab::sdk::detail::env_table<Lift>(); }
}  // namespace

TEST_CASE("lift spec", "[arm][lift]") {
  CEnv env(api());
  REQUIRE(env.ok());
  const siglab_env_spec& s = env.spec();
  CHECK(s.obs_dim == 42);
  CHECK(s.act_dim == 7);
  CHECK(s.horizon == 50);
  for (uint32_t i = 0; i < 7; ++i) {
    CHECK(s.act_low[i] == -1.0f);
    CHECK(s.act_high[i] == 1.0f);
  }
  REQUIRE(s.reward_level_count == 2);
  CHECK(std::vector<float>(s.reward_levels, s.reward_levels + 2) == std::vector<float>{-1, 0});
  CHECK(std::vector<uint8_t>(s.level_terminal, s.level_terminal + 2) == std::vector<uint8_t>{0, 1});
  CHECK(std::vector<uint8_t>(s.level_success, s.level_success + 2) == std::vector<uint8_t>{0, 1});
  CHECK(s.has_demonstrator == 1);
  CHECK(s.control_dt == Approx(0.05));
}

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

TEST_CASE("lift: the closed gripper holds the cube while lifting; the open one cannot lift it", "[arm][lift][physics]") {
  Lift env{default_context()};
  std::vector<float> obs(42), act(7);
  env.reset(7, obs);
  siglab::sdk::StepResult r;
  for (int t = 0; t < 50 && !r.terminated; ++t) {
    env.demo_act(act);
    r = env.step(act, obs);
  }
  REQUIRE(r.success);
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
    r = env.step(act, obs);
    REQUIRE(!r.success);
    if (r.truncated) break;
  }
  CHECK(odekit::position(env.cube().body)[2] < Lift::kTableTop + 0.03);
}

TEST_CASE("lift golden trajectory", "[arm][lift][determinism]") {
  // Changes only on purpose (new dynamics, geometry or RNG use); same build, same machine kind.
  CEnv env(api());
  CHECK(siglab::test::trajectory_hash(env, 2026, 120) == 0xead90b6271eb84d1ull);
}

TEST_CASE("lift: two instances stepped alternately each match one stepped alone", "[arm][lift][determinism]") {
  CEnv x(api()), y(api()), lone(api());
  CHECK(siglab::test::interleaved_hash(x, y, 31, 40) == siglab::test::interleaved_hash(lone, lone, 31, 40));
}

TEST_CASE("lift: bad actions are refused and the env keeps working", "[arm][lift][errors]") {
  CEnv env(api());
  REQUIRE(env.reset(4) == SIGLAB_OK);
  CHECK(env.step(env.act.data(), 6) == SIGLAB_E_INVALID_ARGUMENT);
  std::vector<float> bad(7, 0.0f);
  bad[2] = std::nanf("");
  CHECK(env.step(bad.data(), 7) == SIGLAB_E_INVALID_ARGUMENT);
  bad[2] = INFINITY;
  CHECK(env.step(bad.data(), 7) == SIGLAB_E_INVALID_ARGUMENT);
  std::fill(env.act.begin(), env.act.end(), 0.0f);
  CHECK(env.step() == SIGLAB_OK);
  CHECK(std::isfinite(env.obs[0]));
}

TEST_CASE("lift: a loaded checkpoint continues bit for bit", "[arm][lift][state]") {
  CHECK(siglab::test::checkpoint_round_trip<Lift>(12));
}
