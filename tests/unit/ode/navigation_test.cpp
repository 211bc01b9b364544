#include "env_harness.hpp"
#include "navigation.hpp"

#include <catch2/catch.hpp>

using siglab::envs::Navigation;
using siglab::test::CEnv;

namespace {
const siglab_env_api* api() { return siglab::sdk::detail::env_table<Navigation>(); }
}  // namespace

TEST_CASE("navigation spec", "[ode][navigation]") {
  CEnv env(api());
  REQUIRE(env.ok());
  const siglab_env_spec& s = env.spec();
  CHECK(s.obs_dim == 2);
  CHECK(s.act_dim == 2);
  CHECK(s.horizon == 100);
  for (uint32_t i = 0; i < 2; ++i) {
    CHECK(s.act_low[i] == -1.0f);
    CHECK(s.act_high[i] == 1.0f);
  }
  REQUIRE(s.reward_level_count == 3);
  CHECK(std::vector<float>(s.reward_levels, s.reward_levels + 3) == std::vector<float>{-100, -1, 0});
  CHECK(std::vector<uint8_t>(s.level_terminal, s.level_terminal + 3) == std::vector<uint8_t>{1, 0, 1});
  CHECK(std::vector<uint8_t>(s.level_success, s.level_success + 3) == std::vector<uint8_t>{0, 0, 1});
  CHECK(s.has_demonstrator == 1);
}

TEST_CASE("navigation starts near (20, 75) and observes the scaled position", "[ode][navigation]") {
  CEnv env(api());
  REQUIRE(env.reset(3) == SIGLAB_OK);
  CHECK(env.obs[0] * 180.0 == Approx(20.0).margin(4.0));
  CHECK(env.obs[1] * 150.0 == Approx(75.0).margin(4.0));
}

TEST_CASE("navigation walls: strict interior, slit open", "[ode][navigation]") {
  siglab_create_args args{};
  args.struct_size = sizeof args;
  Navigation nav{siglab::sdk::Context(args)};
  CHECK(nav.in_wall(90, 20));
  CHECK(nav.in_wall(81, 100));
  CHECK_FALSE(nav.in_wall(90, 42.5));  // the slit
  CHECK_FALSE(nav.in_wall(80, 20));    // on the face: not strictly inside
  CHECK_FALSE(nav.in_wall(90, 40));
  CHECK_FALSE(nav.in_wall(90, 0));
  CHECK_FALSE(nav.in_wall(79.9, 20));
  CHECK_FALSE(nav.in_wall(100.1, 120));
}

TEST_CASE("a step into a wall ends navigation with -100, terminated", "[ode][navigation]") {
  siglab_create_args args{};
  args.struct_size = sizeof args;
  Navigation nav{siglab::sdk::Context(args)};
  std::vector<float> obs(2);
  nav.reset(1, obs);
  nav.set_position(78.5, 20.0);
  const float right[2] = {1.0f, 0.0f};
  const auto r = nav.step(right, obs);
  CHECK(r.reward == -100.0f);
  CHECK(r.terminated);
  CHECK_FALSE(r.truncated);
  CHECK_FALSE(r.success);
}

TEST_CASE("reaching the goal ends navigation with 0, success", "[ode][navigation]") {
  siglab_create_args args{};
  args.struct_size = sizeof args;
  Navigation nav{siglab::sdk::Context(args)};
  std::vector<float> obs(2);
  nav.reset(1, obs);
  nav.set_position(155.0, 75.0);
  const float right[2] = {1.0f, 0.0f};
  auto r = nav.step(right, obs);  // 158: inside the radius-3 goal
  CHECK(r.reward == 0.0f);
  CHECK(r.terminated);
  CHECK(r.success);
  nav.reset(1, obs);
  nav.set_position(150.0, 75.0);
  r = nav.step(right, obs);  // 153: not yet
  CHECK(r.reward == -1.0f);
  CHECK_FALSE(r.terminated);
}

TEST_CASE("navigation clips the state to the box", "[ode][navigation]") {
  CEnv env(api());
  REQUIRE(env.reset(4) == SIGLAB_OK);
  const float left[2] = {-1.0f, 1.0f};
  for (int t = 0; t < 30; ++t) REQUIRE(env.step(left, 2) == SIGLAB_OK);
  CHECK(env.obs[0] == 0.0f);
  CHECK(env.obs[1] >= 0.0f);
  CHECK(env.obs[1] <= 1.0f);
}

TEST_CASE("navigation saves and restores its state, RNG included", "[ode][navigation]") {
  CEnv env(api());
  REQUIRE(env.reset(8) == SIGLAB_OK);
  const float a[2] = {0.5f, -0.2f};
  for (int t = 0; t < 5; ++t) REQUIRE(env.step(a, 2) == SIGLAB_OK);
  size_t needed = 0;
  CHECK(env.api()->save_state(env.handle(), nullptr, 0, &needed) == SIGLAB_E_BUFFER_TOO_SMALL);
  std::vector<uint8_t> state(needed);
  REQUIRE(env.api()->save_state(env.handle(), state.data(), state.size(), &needed) == SIGLAB_OK);
  std::vector<std::vector<float>> first;
  for (int t = 0; t < 5; ++t) {
    REQUIRE(env.step(a, 2) == SIGLAB_OK);
    first.push_back(env.obs);
  }
  REQUIRE(env.api()->load_state(env.handle(), state.data(), state.size()) == SIGLAB_OK);
  for (int t = 0; t < 5; ++t) {
    REQUIRE(env.step(a, 2) == SIGLAB_OK);
    CHECK(env.obs == first[t]);
  }
  CHECK(env.api()->load_state(env.handle(), state.data(), state.size() - 1) == SIGLAB_E_INVALID_ARGUMENT);
}

TEST_CASE("navigation golden trajectory", "[ode][navigation][determinism]") {
  CEnv env(api());
  // Changes only on purpose (a new dynamics or RNG); same build, same machine kind.
  CHECK(siglab::test::trajectory_hash(env, 2026, 200) == 0x418b557d0a728322ull);
}
