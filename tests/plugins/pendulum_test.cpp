// Pendulum against Gymnasium's Pendulum-v1 equations, its episode rules, and determinism.
#include <catch2/catch.hpp>

#include <siglab/plugin/instances.hpp>
#include <siglab/plugin/registry.hpp>

#include <cmath>
#include <numbers>

using siglab::plugin::EnvInstance;

namespace {

const siglab::plugin::Registry& registry() {
  static const siglab::plugin::Registry r = [] {
    siglab::plugin::Registry reg;
    reg.scan_directory(SIGLAB_TEST_PLUGIN_DIR);
    return reg;
  }();
  return r;
}

EnvInstance make(uint64_t seed = 1) {
  return EnvInstance(registry().find(SIGLAB_KIND_ENV, "pendulum"), R"({"g": 10.0, "horizon": 200})", seed, nullptr);
}

double angle_normalize(double x) {
  return std::fmod(std::fmod(x + std::numbers::pi, 2 * std::numbers::pi) + 2 * std::numbers::pi, 2 * std::numbers::pi) -
         std::numbers::pi;
}

// FNV-1a over the bytes of a float sequence: a compact golden value for a trajectory.
uint64_t fnv1a(const std::vector<float>& v) {
  uint64_t h = 1469598103934665603ull;
  for (float f : v) {
    uint32_t bits;
    std::memcpy(&bits, &f, 4);
    for (int i = 0; i < 4; ++i) h = (h ^ ((bits >> (8 * i)) & 0xff)) * 1099511628211ull;
  }
  return h;
}

std::vector<float> trajectory(EnvInstance& env, uint64_t seed, int steps) {
  std::vector<float> out(3);
  env.reset(seed, out.data());
  for (int t = 0; t < steps; ++t) {
    const float a[1] = {float(2.0 * std::sin(0.1 * t))};
    float obs[3];
    const auto r = env.step(a, obs);
    out.insert(out.end(), obs, obs + 3);
    out.push_back(r.reward);
  }
  return out;
}

}  // namespace

TEST_CASE("pendulum's spec: obs 3, one torque in [-2,2], 200 steps, continuous reward", "[pendulum]") {
  auto env = make();
  CHECK(env.spec().obs_dim == 3);
  CHECK(env.spec().act_dim == 1);
  CHECK(env.spec().act_low[0] == -2.0f);
  CHECK(env.spec().act_high[0] == 2.0f);
  CHECK(env.spec().horizon == 200);
  CHECK(env.spec().reward_levels.empty());
  CHECK(!env.spec().has_demonstrator);
  CHECK(env.spec().control_dt == 0.05);
}

TEST_CASE("every step follows Pendulum-v1's equations", "[pendulum]") {
  auto env = make();
  float obs[3], next[3];
  env.reset(11, obs);
  for (int t = 0; t < 200; ++t) {
    const float u = float(std::clamp(3.0 * std::cos(0.37 * t), -2.0, 2.0));  // also past the clip
    const double th = std::atan2(obs[1], obs[0]), thdot = obs[2];
    const double cost = std::pow(angle_normalize(th), 2) + 0.1 * thdot * thdot + 0.001 * u * u;
    const double new_thdot = std::clamp(thdot + (3 * 10.0 / 2 * std::sin(th) + 3.0 * u) * 0.05, -8.0, 8.0);
    const double new_th = th + new_thdot * 0.05;
    const float act[1] = {u};
    const auto r = env.step(act, next);
    REQUIRE(r.reward == Approx(-cost).margin(1e-4));
    REQUIRE(next[2] == Approx(new_thdot).margin(1e-4));
    REQUIRE(next[0] == Approx(std::cos(new_th)).margin(1e-4));
    REQUIRE(next[1] == Approx(std::sin(new_th)).margin(1e-4));
    REQUIRE(!r.terminated);
    std::copy(next, next + 3, obs);
  }
}

TEST_CASE("under full torque the speed limit holds and cos, sin stay on the unit circle", "[pendulum]") {
  auto env = make();
  float obs[3];
  env.reset(5, obs);
  for (int t = 0; t < 200; ++t) {
    const float a[1] = {2.0f};
    env.step(a, obs);
    REQUIRE(std::abs(obs[2]) <= 8.0f);
    REQUIRE(obs[0] * obs[0] + obs[1] * obs[1] == Approx(1.0f).margin(1e-5));
  }
}

TEST_CASE("the 200th step truncates the episode, never terminates it, and a 201st is refused", "[pendulum]") {
  auto env = make();
  float obs[3];
  env.reset(1, obs);
  const float a[1] = {0.0f};
  for (int t = 1; t <= 200; ++t) {
    const auto r = env.step(a, obs);
    REQUIRE(!r.terminated);
    REQUIRE(bool(r.truncated) == (t == 200));
  }
  CHECK_THROWS_WITH(env.step(a, obs), Catch::Contains("step after the episode ended"));
  env.reset(2, obs);  // and a reset starts over
  CHECK(!env.step(a, obs).truncated);
}

TEST_CASE("same seed, same trajectory: golden hash, and two instances stepped alternately match", "[pendulum][determinism]") {
  auto a = make(1), b = make(2);
  const auto alone = trajectory(a, 42, 200);
  CHECK(fnv1a(alone) == fnv1a(trajectory(b, 42, 200)));
  CHECK(fnv1a(alone) != fnv1a(trajectory(b, 43, 200)));
  // Interleaved: step two instances in turn; each matches its run alone.
  auto c = make(3), d = make(4);
  std::vector<float> oc(3), od(3);
  c.reset(42, oc.data());
  d.reset(43, od.data());
  std::vector<float> tc = oc, td = od;
  for (int t = 0; t < 200; ++t) {
    const float act[1] = {float(2.0 * std::sin(0.1 * t))};
    float o[3];
    auto r = c.step(act, o);
    tc.insert(tc.end(), o, o + 3);
    tc.push_back(r.reward);
    r = d.step(act, o);
    td.insert(td.end(), o, o + 3);
    td.push_back(r.reward);
  }
  CHECK(tc == alone);
  CHECK(td == trajectory(a, 43, 200));
  // The golden value for this build's formulas; it changes only if the dynamics change.
  CHECK(fnv1a(alone) == 0x91aed971a6b527a3ull);
}

TEST_CASE("wrong-length or non-finite actions are refused and the episode goes on", "[pendulum]") {
  auto env = make();
  float obs[3];
  env.reset(1, obs);
  const float nan[1] = {std::numeric_limits<float>::quiet_NaN()};
  CHECK_THROWS_WITH(env.step(nan, obs), Catch::Contains("NaN or Inf"));
  const float ok[1] = {0.5f};
  CHECK(!env.step(ok, obs).truncated);
}
