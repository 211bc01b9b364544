// The interaction schedule: always before the switch, f_less env steps per timestep after it.
#include <catch2/catch.hpp>

#include "run/schedule.hpp"

using siglab::run::InteractionSchedule;
using siglab::run::ScheduleConfig;

TEST_CASE("never: every timestep interacts and no switch happens", "[schedule]") {
  InteractionSchedule s(ScheduleConfig{"never", 0, 0.004});
  for (int t = 1; t <= 1000; ++t) {
    REQUIRE(s.interacts());
    REQUIRE(!s.should_switch(t, true));
  }
}

TEST_CASE("fixed: switches at switch_at, then exactly floor(f_less * k) steps in k timesteps", "[schedule]") {
  InteractionSchedule s(ScheduleConfig{"fixed", 500, 0.004});
  int steps = 0;
  for (int t = 1; t <= 10500; ++t) {
    if (s.should_switch(t, false)) s.switch_now(t);
    steps += s.interacts();
  }
  CHECK(s.switched_at() == 500);
  // 499 timesteps before the switch interact; the 10001 from t = 500 on give floor(0.004 * 10001).
  CHECK(steps == 499 + 40);
}

TEST_CASE("adaptive: switches when the generator is ready, once", "[schedule]") {
  InteractionSchedule s(ScheduleConfig{"adaptive", 0, 0.008});
  CHECK(!s.should_switch(10, false));
  CHECK(s.should_switch(11, true));
  s.switch_now(11);
  CHECK(!s.should_switch(12, true));
  CHECK(s.interaction_rate() == 0.008);
}
