#include "env_harness.hpp"
#include "navigation.hpp"

#include "spec_checks.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using siglab::envs::Navigation;
using siglab::test::CEnv;
using siglab::test::check_task_spec;

namespace {
const siglab_env_api* api() { return siglab::test::env_api<Navigation>(); }

siglab::sdk::Context context(const char* config = "{}") {
  static siglab_create_args args{};
  args.struct_size = sizeof args;
  args.config_json = config;
  return siglab::sdk::Context(args);
}

// A scripted policy that slides along the box edge y = edge: down (or up) to the edge, then
// right along it past the wall, then to the goal. MCAC's wall test let it through every time.
void edge_hugging_act(const Navigation& nav, double edge, float act[2]) {
  const float toward_edge = edge < 1.0 ? -1.0f : 1.0f;
  if (nav.x() < 101.0 && std::abs(nav.y() - edge) > 0.5) {
    act[0] = 0.0f;
    act[1] = toward_edge;
  } else if (nav.x() < 101.0) {
    act[0] = 1.0f;
    act[1] = toward_edge;  // keep pressing into the edge: the clamp holds the point on it
  } else {
    const double dx = Navigation::kGoalX - nav.x(), dy = Navigation::kGoalY - nav.y();
    const double m = std::max(std::abs(dx), std::abs(dy));
    act[0] = static_cast<float>(dx / m);
    act[1] = static_cast<float>(dy / m);
  }
}
}  // namespace

TEST_CASE("navigation spec", "[ode][navigation]") {
  CEnv env(api());
  REQUIRE(env.ok());
  check_task_spec(env.spec(), {2, 2, 100, {-100, -1, 0}, {1, 0, 1}, {0, 0, 1}});
}

TEST_CASE("navigation starts near (20, 75) and observes the scaled position", "[ode][navigation]") {
  CEnv env(api());
  REQUIRE(env.reset(3) == SIGLAB_OK);
  CHECK(env.obs[0] * 180.0 == Approx(20.0).margin(4.0));
  CHECK(env.obs[1] * 150.0 == Approx(75.0).margin(4.0));
}

TEST_CASE("navigation walls: strict interior, slit open, closed at the box edges", "[ode][navigation]") {
  Navigation nav{context()};
  CHECK(nav.in_wall(90, 20));
  CHECK(nav.in_wall(81, 100));
  CHECK_FALSE(nav.in_wall(90, 42.5));  // the slit
  CHECK_FALSE(nav.in_wall(80, 20));    // on the face: not strictly inside
  CHECK_FALSE(nav.in_wall(90, 40));
  CHECK_FALSE(nav.in_wall(79.9, 20));
  CHECK_FALSE(nav.in_wall(100.1, 120));
  // The walls reach past the box, so the edges the state is clamped to are inside them.
  CHECK(nav.in_wall(90, 0));
  CHECK(nav.in_wall(90, 150));
  CHECK(nav.in_wall(80.01, 0));
}

TEST_CASE("navigation segment test: corners and faces", "[ode][navigation]") {
  Navigation nav{context()};
  CHECK(nav.crosses_wall(78.5, 38, 81.5, 41));      // cuts the lower wall's corner, ends in the slit
  CHECK(nav.crosses_wall(101, 47, 99, 44));         // cuts the upper wall's corner from the right
  CHECK(nav.crosses_wall(79, 20, 79, 20.5) == false);
  CHECK(nav.crosses_wall(79, 42.5, 82, 42.5) == false);  // into the slit
  CHECK(nav.crosses_wall(78, 42, 101, 43) == false);     // straight through the slit
  CHECK(nav.crosses_wall(79, 40, 85, 40) == false);      // along the face y = 40
  CHECK(nav.crosses_wall(77, 0, 80, 0) == false);        // up to the face x = 80
  CHECK(nav.crosses_wall(78, 0, 81, 0));                 // along the box edge into the wall
  CHECK(nav.crosses_wall(90, 20, 90, 20));               // a point inside: the point test
}

TEST_CASE("a step that cuts a wall corner collides", "[ode][navigation]") {
  Navigation nav{context(R"({"noise_std": 0})")};
  std::vector<float> obs(2);
  nav.reset(1, obs);
  nav.set_position(78.5, 38.0);
  const float up_right[2] = {1.0f, 1.0f};
  REQUIRE_FALSE(nav.in_wall(81.5, 41.0));  // the end point alone is in the slit
  const auto r = nav.step(up_right, obs);
  CHECK(nav.x() == Approx(81.5));
  CHECK(nav.y() == Approx(41.0));
  CHECK(r.reward == Navigation::kCollisionReward);
  CHECK(r.terminated);
}

TEST_CASE("sliding along the box edge past the wall collides, from either edge", "[ode][navigation]") {
  Navigation nav{context()};
  std::vector<float> obs(2);
  float act[2];
  for (double edge : {0.0, Navigation::kHeight}) {
    int collisions = 0, past_wall = 0;
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      nav.reset(seed, obs);
      siglab::sdk::StepResult r;
      do {
        edge_hugging_act(nav, edge, act);
        r = nav.step(act, obs);
      } while (!r.terminated && !r.truncated);
      collisions += r.reward == Navigation::kCollisionReward ? 1 : 0;
      past_wall += nav.x() > Navigation::kWallX1 ? 1 : 0;
      if (r.reward == Navigation::kCollisionReward) CHECK(nav.x() > Navigation::kWallX0);  // at the wall, not before
    }
    INFO("edge y = " << edge);
    CHECK(collisions == 20);
    CHECK(past_wall == 0);
  }
}

TEST_CASE("the noiseless slit route reaches the goal", "[ode][navigation]") {
  Navigation nav{context(R"({"noise_std": 0})")};
  std::vector<float> obs(2), act(2);
  for (uint64_t seed : {1u, 2u, 3u}) {
    nav.reset(seed, obs);
    siglab::sdk::StepResult r;
    do {
      nav.demo_act(act);
      r = nav.step(act, obs);
    } while (!r.terminated && !r.truncated);
    CHECK(r.success);
  }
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
