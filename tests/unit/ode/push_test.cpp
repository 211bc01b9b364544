#include "env_harness.hpp"
#include "push.hpp"

#include "spec_checks.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using siglab::envs::Push;
using siglab::test::CEnv;
using siglab::test::default_context;
using siglab::test::check_task_spec;

namespace {
const siglab_env_api* api() { return siglab::test::env_api<Push>(); }
double distance_xy(const odekit::Vec3& a, const odekit::Vec3& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }
}  // namespace

TEST_CASE("push spec", "[ode][push]") {
  CEnv env(api());
  REQUIRE(env.ok());
  check_task_spec(env.spec(), {27, 2, 150, {-3, -2, -1, 0}, {0, 0, 0, 1}, {0, 0, 0, 1}});
}

TEST_CASE("push reset is deterministic and settled: blocks apart, upright, at rest", "[ode][push]") {
  CEnv a(api()), b(api());
  REQUIRE(a.reset(1) == SIGLAB_OK);
  REQUIRE(b.reset(99) == SIGLAB_OK);
  CHECK(a.obs == b.obs);
  const float* o = a.obs.data() + 6;
  for (int i = 0; i < 3; ++i) {
    CHECK(o[7 * i + 1] == Approx(-0.03).margin(1e-4));
    CHECK(o[7 * i + 2] == Approx(0.06).margin(1e-3));
    CHECK(o[7 * i + 3] == Approx(1.0).margin(1e-6));
  }
  CHECK(o[7] == Approx(0.0).margin(1e-4));
  CHECK(o[7] - o[0] > 0.08);  // no overlap left
  CHECK(o[14] - o[7] > 0.08);
  // Nothing moves while the pusher waits.
  std::fill(a.act.begin(), a.act.end(), 0.0f);
  for (int t = 0; t < 10; ++t) REQUIRE(a.step() == SIGLAB_OK);
  for (int i = 0; i < 21; ++i) CHECK(a.obs[6 + i] == Approx(b.obs[6 + i]).margin(2e-4));
  CHECK(a.result.reward == -3.0f);
}

TEST_CASE("a pushed block moves and an untouched block stays", "[ode][push][physics]") {
  Push env{default_context()};
  std::vector<float> obs(27), act(2);
  env.reset(3, obs);
  const odekit::Vec3 first = odekit::position(env.blocks()[0].body);
  const odekit::Vec3 last = odekit::position(env.blocks()[2].body);
  siglab::sdk::StepResult r;
  int t = 0;
  for (; t < 150 && env.blocks_done() == 0; ++t) {
    env.demo_act(act);
    r = env.step(act, obs);
  }
  REQUIRE(env.blocks_done() == 1);
  CHECK(r.reward == -2.0f);
  CHECK(Push::block_done(odekit::position(env.blocks()[0].body)));
  CHECK(distance_xy(odekit::position(env.blocks()[0].body), first) > 0.045);
  CHECK(distance_xy(odekit::position(env.blocks()[2].body), last) < 1e-3);
}

TEST_CASE("push golden trajectory", "[ode][push][determinism]") {
  // Changes only on purpose (new dynamics, geometry or RNG use); same build, same machine kind.
  CEnv env(api());
  CHECK(siglab::test::trajectory_hash(env, 2026, 200) == 0x3a739defc12c82e2ull);
}
