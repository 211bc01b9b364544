// Success rates over 50 seeded episodes: every demonstrator >= 90%, a uniform random policy <= 5%.
#include "env_harness.hpp"
#include "extraction.hpp"
#include "navigation.hpp"
#include "push.hpp"

#include <catch2/catch.hpp>

using siglab::envs::Extraction;
using siglab::envs::Navigation;
using siglab::envs::Push;

TEMPLATE_TEST_CASE("the demonstrator succeeds in at least 90% of 50 seeded episodes", "[ode][demo][slow]",
                   Navigation, Extraction, Push) {
  siglab::test::CEnv env(siglab::sdk::detail::env_table<TestType>());
  const double rate = siglab::test::success_rate(env, 50, true);
  INFO(TestType::name << " demonstrator success " << rate);
  CHECK(rate >= 0.9);
  WARN(TestType::name << " demonstrator success " << rate);
}

TEMPLATE_TEST_CASE("a uniform random policy succeeds in at most 5% of 50 seeded episodes", "[ode][random][slow]",
                   Navigation, Extraction, Push) {
  siglab::test::CEnv env(siglab::sdk::detail::env_table<TestType>());
  const double rate = siglab::test::success_rate(env, 50, false);
  INFO(TestType::name << " random success " << rate);
  CHECK(rate <= 0.05);
  WARN(TestType::name << " random success " << rate);
}
