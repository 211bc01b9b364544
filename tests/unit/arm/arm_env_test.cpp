// What Lift and Door share through odekit::ArmEnv: the spec, refusing bad actions, independent
// instances and exact checkpoints.
#include "arm_harness.hpp"
#include "door.hpp"
#include "lift.hpp"

#include "spec_checks.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <thread>

using siglab::envs::Door;
using siglab::envs::Lift;
using siglab::test::CEnv;
using siglab::test::check_task_spec;

namespace {
template <class T>
const siglab_env_api* api() {
  return siglab::sdk::detail::env_table<T>();
}
template <class T>
constexpr uint32_t kObsDim = std::is_same_v<T, Lift> ? 42 : 46;
}  // namespace

TEMPLATE_TEST_CASE("arm task spec: obs 42 / 46, act 7 in [-1, 1], horizon 50, rewards {-1, 0}", "[arm][spec]", Lift,
                   Door) {
  CEnv env(api<TestType>());
  REQUIRE(env.ok());
  check_task_spec(env.spec(), {kObsDim<TestType>, 7, 50, {-1, 0}, {0, 1}, {0, 1}});
  CHECK(env.spec().control_dt == Approx(0.05));
}

TEMPLATE_TEST_CASE("arm task: a bad config is refused", "[arm][errors]", Lift, Door) {
  CHECK(CEnv(api<TestType>(), R"({"substeps": 0})").create_status() == SIGLAB_E_BAD_CONFIG);
  CHECK(CEnv(api<TestType>(), R"({"physics_dt": "fast"})").create_status() == SIGLAB_E_BAD_CONFIG);
}

TEMPLATE_TEST_CASE("arm task: bad actions are refused and the env keeps working", "[arm][errors]", Lift, Door) {
  CEnv env(api<TestType>());
  REQUIRE(env.reset(4) == SIGLAB_OK);
  CHECK(env.step(env.act.data(), 6) == SIGLAB_E_INVALID_ARGUMENT);
  CHECK(env.step(env.act.data(), 8) == SIGLAB_E_INVALID_ARGUMENT);
  std::vector<float> bad(7, 0.0f);
  bad[2] = std::nanf("");
  CHECK(env.step(bad.data(), 7) == SIGLAB_E_INVALID_ARGUMENT);
  bad[2] = 0.0f;
  bad[6] = -INFINITY;
  CHECK(env.step(bad.data(), 7) == SIGLAB_E_INVALID_ARGUMENT);
  std::fill(env.act.begin(), env.act.end(), 0.0f);
  CHECK(env.step() == SIGLAB_OK);
  for (float v : env.obs) CHECK(std::isfinite(v));
}

TEMPLATE_TEST_CASE("arm task: a step before reset is refused", "[arm][errors]", Lift, Door) {
  CEnv env(api<TestType>());
  CHECK(env.step() == SIGLAB_E_BAD_STATE);
  CHECK(env.demo() == SIGLAB_E_BAD_STATE);
}

TEMPLATE_TEST_CASE("arm task: two instances stepped alternately each match one stepped alone", "[arm][determinism]",
                   Lift, Door) {
  CEnv x(api<TestType>()), y(api<TestType>()), lone(api<TestType>());
  CHECK(siglab::test::interleaved_hash(x, y, 31, 40) == siglab::test::interleaved_hash(lone, lone, 31, 40));
}

TEMPLATE_TEST_CASE("arm task: a loaded checkpoint continues bit for bit", "[arm][state]", Lift, Door) {
  CHECK(siglab::test::checkpoint_round_trip<TestType>(12));
}

TEMPLATE_TEST_CASE("arm task: instances in two threads give the serial trajectories", "[arm][determinism][threads]",
                   Lift, Door) {
  CEnv serial(api<TestType>());
  const uint64_t want = siglab::test::trajectory_hash(serial, 77, 60);
  uint64_t got[2] = {0, 0};
  std::thread workers[2];
  for (int i = 0; i < 2; ++i)
    workers[i] = std::thread([&got, i] {
      CEnv env(api<TestType>());
      got[i] = siglab::test::trajectory_hash(env, 77, 60);
    });
  for (auto& w : workers) w.join();
  CHECK(got[0] == want);
  CHECK(got[1] == want);
}

TEMPLATE_TEST_CASE("arm task: observations stay inside the bounds the spec declares", "[arm][bounds]", Lift, Door) {
  CEnv env(siglab::sdk::detail::env_table<TestType>());
  REQUIRE(env.ok());
  REQUIRE(env.spec().obs_low != nullptr);
  // Every entry is bounded: a model's imagined states (SIG, MBPO) are clamped to these.
  CHECK(siglab::test::first_unbounded_entry(env.spec()) == -1);
  CHECK(siglab::test::obs_bounds_violation(env, 40, false) == "");
  CHECK(siglab::test::obs_bounds_violation(env, 3, true) == "");
}
