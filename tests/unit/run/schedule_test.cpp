// The interaction schedule: always before the switch, f_less env steps per timestep after it.
#include <catch2/catch.hpp>

#include <siglab/run/schedule.hpp>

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

TEST_CASE("switch back: readiness withdrawn for K timesteps, then a switch on fresh readiness", "[schedule]") {
  ScheduleConfig c{"adaptive", 0, 0.5};
  c.switch_back_after = 3;
  InteractionSchedule s(c);
  REQUIRE(s.should_switch(5, true));
  s.switch_now(5);
  CHECK(s.should_switch_back(false, std::nullopt).empty());
  CHECK(s.should_switch_back(true, std::nullopt).empty());  // one ready reading restarts the count
  CHECK(s.should_switch_back(false, std::nullopt).empty());
  CHECK(s.should_switch_back(false, std::nullopt).empty());
  CHECK(s.should_switch_back(false, std::nullopt) == "switch_ready read 0 for 3 timesteps");
  s.switch_back();
  CHECK(!s.reduced());
  CHECK(s.interaction_rate() == 1.0);
  CHECK(s.interacts());
  // Ready again without a 0 in between is not fresh readiness; 0 then 1 is.
  CHECK(!s.should_switch(10, true));
  CHECK(!s.should_switch(11, false));
  CHECK(s.should_switch(12, true));
  s.switch_now(12);
  CHECK(s.switched_at() == 5);  // the first switch stays T_sig
  CHECK(s.reduced());
}

TEST_CASE("switch back: evaluation success falls by the set drop after the switch", "[schedule]") {
  ScheduleConfig c{"fixed", 100, 0.01};
  c.switch_back_drop = 0.4;
  InteractionSchedule s(c);
  REQUIRE(s.should_switch(100, false));
  s.switch_now(100, 0.8);
  CHECK(s.should_switch_back(false, 0.6).empty());  // 0.2 below: within the drop
  CHECK(s.should_switch_back(false, std::nullopt).empty());
  CHECK(s.should_switch_back(false, 0.4) == "evaluation success fell from 0.800000 to 0.400000");
  s.switch_back();
  // Fixed mode switches once: never again.
  for (int t = 101; t < 200; ++t) CHECK(!s.should_switch(t, t % 2 == 0));
  // Without an evaluation before the switch, the first one after it is the reference.
  InteractionSchedule late(c);
  late.switch_now(100);
  CHECK(late.should_switch_back(false, 1.0).empty());
  CHECK(late.should_switch_back(false, 0.6) == "evaluation success fell from 1.000000 to 0.600000");
}

TEST_CASE("switch back state survives a checkpoint", "[schedule]") {
  ScheduleConfig c{"adaptive", 0, 0.5};
  c.switch_back_after = 2;
  InteractionSchedule a(c), b(c);
  a.switch_now(7, 0.5);
  (void)a.should_switch_back(false, std::nullopt);
  siglab::nn::ByteWriter w;
  a.save(w);
  const auto bytes = w.take();
  siglab::nn::ByteReader r(bytes);
  b.load(r);
  CHECK(b.should_switch_back(false, std::nullopt) == "switch_ready read 0 for 2 timesteps");
  CHECK(b.switched_at() == 7);
}
