#include "env_harness.hpp"
#include "extraction.hpp"

#include "spec_checks.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using siglab::envs::Extraction;
using siglab::test::CEnv;
using siglab::test::default_context;
using siglab::test::check_task_spec;

namespace {
const siglab_env_api* api() { return siglab::test::env_api<Extraction>(); }
}  // namespace

TEST_CASE("extraction spec", "[ode][extraction]") {
  CEnv env(api());
  REQUIRE(env.ok());
  check_task_spec(env.spec(), {27, 4, 50, {-1, 0}, {0, 1}, {0, 1}});
  CHECK(env.spec().control_dt == Approx(0.1));
}

TEST_CASE("extraction reset: gripper at its start, three upright blocks in a row, red in the middle",
          "[ode][extraction]") {
  CEnv env(api());
  for (uint64_t seed : {1u, 2u, 3u}) {
    REQUIRE(env.reset(seed) == SIGLAB_OK);
    for (int i = 0; i < 6; ++i) CHECK(env.obs[i] == 0.0f);
    const float* b = env.obs.data() + 6;
    for (int i = 0; i < 3; ++i) {
      CHECK(b[7 * i + 2] == Approx(Extraction::kRestZ));
      CHECK(b[7 * i + 3] == 1.0f);  // qw
      CHECK(b[7 * i + 1] == b[8]);  // one row across y
      CHECK(b[8] >= -0.2f);
      CHECK(b[8] <= -0.05f);
    }
    CHECK(b[7] - b[0] == Approx(0.05));
    CHECK(b[14] - b[7] == Approx(0.05));
  }
}

TEST_CASE("the gripper closed on the red block lifts it and holds it for 20 steps", "[ode][extraction][physics]") {
  Extraction env{default_context()};
  std::vector<float> obs(27), act(4);
  env.reset(21, obs);
  REQUIRE(siglab::test::run_demonstrator(env, obs, act, 50).success);
  // Keep squeezing and hold the palm still for 20 more control steps, past the episode's end.
  odekit::Gripper& g = env.gripper();
  const odekit::Vec3 palm = g.palm();
  const double offset = odekit::position(env.blocks()[1].body)[2] - palm[2];
  for (int t = 0; t < 20; ++t) odekit::run_control_step(env.world(), g, palm, palm, 20, 0.005);
  const odekit::Vec3 red = odekit::position(env.blocks()[1].body);
  CHECK(red[2] - Extraction::kRestZ >= 0.03);
  CHECK(std::abs(red[2] - palm[2] - offset) < 0.005);  // slipped less than 5 mm in 2 s
  CHECK(g.jaw_width() == Approx(Extraction::kBlockSize[0]).margin(0.003));
}

TEST_CASE("extraction: the open gripper stays clear of the blocks at reset", "[ode][extraction][physics]") {
  CEnv env(api());
  REQUIRE(env.reset(5) == SIGLAB_OK);
  const std::vector<float> start(env.obs.begin() + 6, env.obs.end());
  std::fill(env.act.begin(), env.act.end(), 0.0f);
  for (int t = 0; t < 10; ++t) REQUIRE(env.step() == SIGLAB_OK);
  for (size_t i = 0; i < start.size(); ++i) CHECK(env.obs[6 + i] == Approx(start[i]).margin(1e-3));
}

TEST_CASE("extraction golden trajectory", "[ode][extraction][determinism]") {
  // Changes only on purpose (new dynamics, geometry or RNG use); same build, same machine kind.
  CEnv env(api());
  CHECK(siglab::test::trajectory_hash(env, 2026, 200) == 0x13bf5504a4f929f6ull);
}
