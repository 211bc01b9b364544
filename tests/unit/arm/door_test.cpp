// Door: reset and observation layout, the latch (shut until the handle turns), the golden trajectory.
#include "arm_harness.hpp"
#include "door.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using siglab::envs::Door;
using siglab::test::CEnv;

using siglab::test::default_context;

namespace {
const siglab_env_api* api() { return siglab::test::env_api<Door>(); }
}  // namespace

TEST_CASE("door reset: closed and latched, obs in the spec's order", "[arm][door]") {
  Door env{default_context()};
  std::vector<float> obs(46);
  for (uint64_t seed : {1u, 2u, 3u}) {
    env.reset(seed, obs);
    CHECK(env.latched());
    CHECK(obs[12] == Approx(0).margin(1e-9));
    CHECK(obs[13] == Approx(0).margin(1e-9));
    for (int i = 0; i < 3; ++i) {
      CHECK(obs[6 + i] == Approx(obs[i] - obs[14 + 21 + i]).margin(1e-6));
      CHECK(obs[9 + i] == Approx(obs[3 + i] - obs[14 + 21 + i]).margin(1e-6));
    }
    CHECK(std::hypot(obs[35], obs[36]) < 0.05);  // TCP over the centre
  }
}

namespace {
// Runs the demonstrator until it holds the lever (or `limit` steps); true if it got there.
bool grasp_lever(Door& env, std::vector<float>& obs, std::vector<float>& act, int limit) {
  for (int t = 0; t < limit; ++t) {
    env.demo_act(act);
    env.step(act, obs);
    if (env.arm().jaw_width() < Door::kLeverThick + 0.004 &&
        (env.arm().tcp().translation() - env.grasp_point()).norm() < 0.02)
      return true;
  }
  return false;
}
}  // namespace

TEST_CASE("door: latched, pulling on the handle does not open it, turned, it opens", "[arm][door][physics]") {
  Door env{default_context()};
  std::vector<float> obs(46), act(7);
  env.reset(3, obs);
  REQUIRE(grasp_lever(env, obs, act, 30));
  // Pull straight toward the arm (-y) for 8 steps without turning the handle.
  const float pull[7] = {0, -1, 0, 0, 0, 0, 1};
  for (int t = 0; t < 8; ++t) {
    const auto r = env.step(pull, obs);
    REQUIRE(!r.success);
  }
  CHECK(env.hinge_angle() < 0.01);
  CHECK(env.latched());

  // The demonstrator turns the handle first: the latch lets go and the door swings open.
  env.reset(3, obs);
  siglab::sdk::StepResult r;
  double handle_when_opening = 0;
  for (int t = 0; t < 50 && !r.terminated; ++t) {
    env.demo_act(act);
    r = env.step(act, obs);
    if (handle_when_opening == 0 && env.hinge_angle() > 0.02) handle_when_opening = env.handle_angle();
  }
  CHECK(r.success);
  CHECK(handle_when_opening >= Door::kUnlatch);
}

TEST_CASE("door: the idle handle rests at 0 after reset and for 1,000 steps", "[arm][door][physics]") {
  // Zero actions hold the arm 20 cm from the lever: nothing but the spring and the stop act on it.
  CEnv env(api(), R"({"horizon": 1000})");
  std::fill(env.act.begin(), env.act.end(), 0.0f);
  for (uint64_t seed : {1u, 2u, 3u}) {
    REQUIRE(env.reset(seed) == SIGLAB_OK);
    double worst = 0;
    for (int t = 0; t < 1000; ++t) {
      REQUIRE(env.step() == SIGLAB_OK);
      worst = std::max(worst, std::abs(double(env.obs[13])));
    }
    INFO("seed " << seed);
    CHECK(worst < 1e-4);  // [rad]; the old spring kicked it to 0.06 at the first step
  }
}

TEST_CASE("door golden trajectory", "[arm][door][determinism]") {
  CEnv env(api());
  CHECK(siglab::test::trajectory_hash(env, 2026, 120) == 0x6660fbd761ac68f2ull);
}
