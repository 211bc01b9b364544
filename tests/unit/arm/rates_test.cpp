// Success rates over 50 seeded episodes: every demonstrator >= 90%, a uniform random policy <= 5%.
#include "door.hpp"
#include "env_harness.hpp"
#include "lift.hpp"

#include <catch2/catch.hpp>

using siglab::envs::Door;
using siglab::envs::Lift;

TEMPLATE_TEST_CASE("the arm demonstrators succeed in at least 90% of 50 seeded episodes", "[arm][demo][slow]", Lift, Door) {
  siglab::test::CEnv env(siglab::sdk::detail::env_table<TestType>());
  const double rate = siglab::test::success_rate(env, 50, true);
  INFO(TestType::name << " demonstrator success " << rate);
  CHECK(rate >= 0.9);
  WARN(TestType::name << " demonstrator success " << rate);
}

TEMPLATE_TEST_CASE("a uniform random policy lifts or opens in at most 5% of 50 seeded episodes", "[arm][random][slow]",
                   Lift, Door) {
  siglab::test::CEnv env(siglab::sdk::detail::env_table<TestType>());
  const double rate = siglab::test::success_rate(env, 50, false);
  INFO(TestType::name << " random success " << rate);
  CHECK(rate <= 0.05);
  WARN(TestType::name << " random success " << rate);
}
