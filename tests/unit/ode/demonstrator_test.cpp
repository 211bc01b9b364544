// Success rates over 100 seeded episodes from each of two seed ranges (100-199 and 1000-1099):
// every demonstrator >= 90%, a uniform random policy <= 5%, in each range.
#include "env_harness.hpp"
#include "extraction.hpp"
#include "navigation.hpp"
#include "push.hpp"

#include <catch2/catch.hpp>

using siglab::envs::Extraction;
using siglab::envs::Navigation;
using siglab::envs::Push;

TEMPLATE_TEST_CASE("the demonstrator succeeds in at least 90% of 100 seeded episodes, twice", "[ode][demo][slow]",
                   Navigation, Extraction, Push) {
  siglab::test::CEnv env(siglab::sdk::detail::env_table<TestType>());
  for (uint64_t first_seed : {100u, 1000u}) {
    const double rate = siglab::test::success_rate(env, 100, true, first_seed);
    INFO(TestType::name << " demonstrator success " << rate << " (seeds from " << first_seed << ")");
    CHECK(rate >= 0.9);
    WARN(TestType::name << " demonstrator success " << rate << " (seeds from " << first_seed << ")");
  }
}

TEMPLATE_TEST_CASE("a uniform random policy succeeds in at most 5% of 100 seeded episodes, twice", "[ode][random][slow]",
                   Navigation, Extraction, Push) {
  siglab::test::CEnv env(siglab::sdk::detail::env_table<TestType>());
  for (uint64_t first_seed : {100u, 1000u}) {
    const double rate = siglab::test::success_rate(env, 100, false, first_seed);
    INFO(TestType::name << " random success " << rate << " (seeds from " << first_seed << ")");
    CHECK(rate <= 0.05);
    WARN(TestType::name << " random success " << rate << " (seeds from " << first_seed << ")");
  }
}
