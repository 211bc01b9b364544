// Eq. 8 over the task's reward levels: inside eps0 of a level -> that level; outside -> uncertain;
// terminal levels say so; continuous tasks pass the prediction through.
#include <catch2/catch.hpp>

#include "reward_filter.hpp"

using siglab::sig::RewardFilter;

TEST_CASE("the reward filter snaps predictions within eps0 of each level and rejects the rest", "[sig][filter]") {
  // Navigation's levels: collision -100 (terminal), step -1, goal 0 (terminal).
  const RewardFilter f({-100.0f, -1.0f, 0.0f}, {1, 0, 1}, 0.01f);
  REQUIRE_FALSE(f.continuous());
  struct Case { float predicted; bool certain; float level; bool terminal; };
  const Case cases[] = {
      {-100.0f, true, -100.0f, true},  {-100.009f, true, -100.0f, true}, {-99.991f, true, -100.0f, true},
      {-99.98f, false, 0, false},      {-100.02f, false, 0, false},
      {-1.0f, true, -1.0f, false},     {-1.009f, true, -1.0f, false},    {-0.991f, true, -1.0f, false},
      {-1.011f, false, 0, false},      {-0.989f, false, 0, false},
      {0.0f, true, 0.0f, true},        {0.0099f, true, 0.0f, true},      {-0.0099f, true, 0.0f, true},
      {0.0101f, false, 0, false},      {-0.0101f, false, 0, false},      {-0.5f, false, 0, false},
      {-50.0f, false, 0, false}};
  for (const Case& c : cases) {
    INFO("prediction " << c.predicted);
    const auto r = f.apply(c.predicted);
    CHECK(r.certain == c.certain);
    if (c.certain) {
      CHECK(r.reward == c.level);
      CHECK(r.terminal == c.terminal);
    }
  }
}

TEST_CASE("overlapping bands pick the nearest level, continuous tasks pass predictions through", "[sig][filter]") {
  const RewardFilter close({0.0f, 0.015f}, {0, 1}, 0.01f);
  CHECK(close.apply(0.006f).reward == 0.0f);
  CHECK(close.apply(0.009f).reward == 0.015f);
  CHECK(close.apply(0.009f).terminal);

  const RewardFilter pendulum({}, {}, 0.01f);
  CHECK(pendulum.continuous());
  const auto r = pendulum.apply(-3.7f);
  CHECK(r.certain);
  CHECK(r.reward == -3.7f);
  CHECK_FALSE(r.terminal);
}
