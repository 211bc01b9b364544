// Imagined trajectories through a hand-set SSG: SIM moves x by +0.3 per step, RIM says -1 until
// x' passes 0.75, then something no level explains. Terminal levels end a trajectory with mask 0.
#include <catch2/catch.hpp>

#include "imagination.hpp"
#include "sig_fakes.hpp"

using namespace siglab;
using sig::Imaginer;
using sig::RewardFilter;
using sig::UncertainPolicy;

namespace {

void zero(nn::Mlp& net) {
  for (float& p : net.params()) p = 0.0f;
}

// obs 2, act 1; the standardiser never saw data, so it is the identity.
sig::Ssg scripted_ssg(float rim_out_bias, float rim_slope) {
  sig::SsgOptions o;
  o.hidden = {1};
  sdk::Rng rng(3);
  sig::Ssg ssg(o, 2, 1, rng);
  zero(ssg.sim());
  ssg.sim().layers()[1].bias(ssg.sim().params().data())(0) = 0.3f;  // s' = s + (0.3, 0)
  zero(ssg.rim());
  const auto& l0 = ssg.rim().layers()[0];
  const auto& l1 = ssg.rim().layers()[1];
  l0.weight(ssg.rim().params().data())(0, 0) = 1.0f;
  l0.bias(ssg.rim().params().data())(0) = -0.75f;  // hidden = relu(x' - 0.75)
  l1.weight(ssg.rim().params().data())(0, 0) = rim_slope;
  l1.bias(ssg.rim().params().data())(0) = rim_out_bias;
  return ssg;
}

struct Rig {
  test::ConstantPolicy policy{{0.25f}};
  test::RecordingSink sink;
  siglab_policy p = policy.c_api();
  siglab_transition_sink s = sink.c_api();
  std::vector<float> starts{0.0f, 1.0f, 0.0f, 2.0f};  // two trajectories, x = 0
};

}  // namespace

TEST_CASE("a certain reward all the way: one trajectory per start, H steps, in time order", "[sig][imagine]") {
  sig::Ssg ssg = scripted_ssg(-1.0f, 0.0f);
  const RewardFilter filter({-1.0f, 0.0f}, {0, 1}, 0.01f);
  Rig rig;
  Imaginer im(2, 1, UncertainPolicy::discard);
  const auto c = im.run(ssg, filter, rig.starts.data(), 2, 4, sdk::Policy(&rig.p), sdk::TransitionSink(&rig.s));
  CHECK(c.trajectories == 2);
  CHECK(c.transitions == 8);
  REQUIRE(rig.sink.trajectories.size() == 2);
  CHECK(rig.policy.calls == 4);  // one batched call per step
  CHECK(rig.policy.rows == 8);
  const auto& t = rig.sink.trajectories[1];
  REQUIRE(t.reward.size() == 4);
  for (int k = 0; k < 4; ++k) {
    CHECK(t.obs[2 * k] == Approx(0.3 * k));
    CHECK(t.obs[2 * k + 1] == Approx(2.0));
    CHECK(t.next_obs[2 * k] == Approx(0.3 * (k + 1)));
    CHECK(t.act[k] == 0.25f);
    CHECK(t.reward[k] == -1.0f);
    CHECK(t.mask[k] == 1.0f);
  }
}

TEST_CASE("a terminal level ends the trajectory with mask 0", "[sig][imagine]") {
  sig::Ssg ssg = scripted_ssg(0.0f, 0.0f);  // RIM says 0: success, terminal
  const RewardFilter filter({-1.0f, 0.0f}, {0, 1}, 0.01f);
  Rig rig;
  Imaginer im(2, 1, UncertainPolicy::discard);
  const auto c = im.run(ssg, filter, rig.starts.data(), 2, 5, sdk::Policy(&rig.p), sdk::TransitionSink(&rig.s));
  CHECK(c.terminal == 2);
  REQUIRE(rig.sink.trajectories.size() == 2);
  CHECK(rig.sink.trajectories[0].mask == std::vector<float>{0.0f});
  CHECK(rig.sink.trajectories[0].reward == std::vector<float>{0.0f});
}

TEST_CASE("an uncertain reward drops the round (paper) or, as an option, truncates it", "[sig][imagine]") {
  // r(x') = -1 + relu(x' - 0.75): -1 at x' = 0.3, 0.6; -0.85 at 0.9 (uncertain).
  sig::Ssg ssg = scripted_ssg(-1.0f, 1.0f);
  const RewardFilter filter({-1.0f, 0.0f}, {0, 1}, 0.01f);
  SECTION("discard") {
    Rig rig;
    Imaginer im(2, 1, UncertainPolicy::discard);
    const auto c = im.run(ssg, filter, rig.starts.data(), 2, 6, sdk::Policy(&rig.p), sdk::TransitionSink(&rig.s));
    CHECK(c.rejected_uncertain == 2);
    CHECK(c.trajectories == 0);
    CHECK(rig.sink.trajectories.empty());
  }
  SECTION("truncate") {
    Rig rig;
    Imaginer im(2, 1, UncertainPolicy::truncate);
    const auto c = im.run(ssg, filter, rig.starts.data(), 2, 6, sdk::Policy(&rig.p), sdk::TransitionSink(&rig.s));
    CHECK(c.truncated_uncertain == 2);
    REQUIRE(rig.sink.trajectories.size() == 2);
    CHECK(rig.sink.trajectories[0].reward == std::vector<float>{-1.0f, -1.0f});
  }
  SECTION("a continuous task keeps the raw prediction") {
    Rig rig;
    Imaginer im(2, 1, UncertainPolicy::discard);
    const auto c = im.run(ssg, RewardFilter({}, {}, 0.01f), rig.starts.data(), 2, 3, sdk::Policy(&rig.p),
                          sdk::TransitionSink(&rig.s));
    CHECK(c.transitions == 6);
    CHECK(rig.sink.trajectories[0].reward[2] == Approx(-0.85));
  }
}

TEST_CASE("imagined states outside the env's observation bounds are clipped, or cut the trajectory",
          "[sig][imagine][bounds]") {
  // SIM adds 0.3 to x per step; bounds x in [0, 0.5]: the second step leaves them.
  sig::Ssg ssg = scripted_ssg(-1.0f, 0.0f);
  const RewardFilter filter({-1.0f, 0.0f}, {0, 1}, 0.01f);
  const std::vector<float> low{0.0f, -10.0f}, high{0.5f, 10.0f};
  Rig rig;
  auto run = [&](std::vector<float> lo, std::vector<float> hi, sig::BoundsPolicy policy) {
    Imaginer im(2, 1, UncertainPolicy::discard);
    im.set_bounds(std::move(lo), std::move(hi), policy);
    return im.run(ssg, filter, rig.starts.data(), 2, 4, sdk::Policy(&rig.p), sdk::TransitionSink(&rig.s));
  };
  SECTION("clip") {
    const auto c = run(low, high, sig::BoundsPolicy::clip);
    CHECK(c.trajectories == 2);
    CHECK(c.clipped_steps == 2 * 3);  // steps 2-4 of both would leave x <= 0.5
    for (const auto& t : rig.sink.trajectories)
      for (size_t k = 0; k < t.reward.size(); ++k) CHECK(t.next_obs[2 * k] <= 0.5f);
  }
  SECTION("cut") {
    const auto c = run(low, high, sig::BoundsPolicy::cut);
    CHECK(c.truncated_out_of_bounds == 2);
    REQUIRE(rig.sink.trajectories.size() == 2);
    for (const auto& t : rig.sink.trajectories) CHECK(t.reward.size() == 1);  // x = 0.3 only
  }
  SECTION("bounds of the wrong size are ignored") {
    CHECK(run({0.0f}, {0.5f}, sig::BoundsPolicy::cut).transitions == 8);
  }
}

TEST_CASE("with the levels classifier a predicted terminal level ends the trajectory with mask 0",
          "[sig][imagine][rim]") {
  // A levels RIM whose logits say -1 until x' passes 0.75, then the goal (0, terminal).
  sig::SsgOptions o;
  o.hidden = {1};
  o.rim = sig::RimKind::levels;
  o.reward_levels = {-1.0f, 0.0f};
  sdk::Rng rng(3);
  sig::Ssg ssg(o, 2, 1, rng);
  zero(ssg.sim());
  ssg.sim().layers()[1].bias(ssg.sim().params().data())(0) = 0.3f;
  zero(ssg.rim());
  const auto& l0 = ssg.rim().layers()[0];
  const auto& l1 = ssg.rim().layers()[1];
  l0.weight(ssg.rim().params().data())(0, 0) = 1.0f;
  l0.bias(ssg.rim().params().data())(0) = -0.75f;                  // hidden = relu(x' - 0.75)
  l1.bias(ssg.rim().params().data())(0) = 5.0f;                    // logit of -1
  l1.weight(ssg.rim().params().data())(1, 0) = 100.0f;             // logit of the goal grows past 0.75
  const RewardFilter filter(sig::RimKind::levels, {-1.0f, 0.0f}, {0, 1}, 0.9f);
  Rig rig;
  Imaginer im(2, 1, UncertainPolicy::discard);
  const auto c = im.run(ssg, filter, rig.starts.data(), 2, 10, sdk::Policy(&rig.p), sdk::TransitionSink(&rig.s));
  CHECK(c.terminal == 2);
  REQUIRE(rig.sink.trajectories.size() == 2);
  for (const auto& t : rig.sink.trajectories) {
    // x' = 0.3, 0.6, 0.9: the third step reaches the goal and ends the trajectory.
    REQUIRE(t.reward.size() == 3);
    CHECK(t.reward == std::vector<float>{-1.0f, -1.0f, 0.0f});
    CHECK(t.mask == std::vector<float>{1.0f, 1.0f, 0.0f});
  }
  CHECK(im.level_steps() == std::vector<int64_t>{4, 2});
}
