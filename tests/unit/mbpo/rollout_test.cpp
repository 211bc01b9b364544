// MBPO's rollouts with an ensemble whose predictions are set by hand (zero weights, chosen output
// biases): a rollout ends at a predicted terminal level, before a state outside the task's bounds,
// and before a step whose elites disagree past the threshold; the schedule's length holds.
#include "model_rollout.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace siglab;

namespace {

constexpr int kObs = 2, kAct = 1;

// Every member predicts s' - s = (delta, delta) and reward r, with log-variance at its lower bound.
mbpo::GaussianEnsemble constant_ensemble(int members, const std::vector<float>& deltas, float r) {
  sdk::Rng rng(1);
  mbpo::EnsembleOptions o;
  o.in = kObs + kAct;
  o.out = kObs + 1;
  o.hidden = {4};
  o.members = members;
  o.weight_decay = {0.0f, 0.0f};
  mbpo::GaussianEnsemble ens(o, rng);
  for (int m = 0; m < members; ++m) {
    nn::Mlp& net = ens.net(m);
    for (auto& p : net.params()) p = 0.0f;
    const nn::Dense& last = net.layers().back();
    auto b = last.bias(net.params().data());
    for (int d = 0; d < kObs; ++d) b(d) = deltas[size_t(m)];
    b(kObs) = r;
    for (int d = 0; d < o.out; ++d) b(o.out + d) = -50.0f;  // raw log-variance far below: lv = min bound
  }
  return ens;
}

struct Collected {
  std::vector<std::vector<float>> next_obs, reward, mask;
};

mbpo::RolloutStats roll(mbpo::GaussianEnsemble& ens, const mbpo::RolloutTask& task, std::vector<int> elites,
                        uint32_t n, uint32_t length, float max_disagreement, Collected& out) {
  mbpo::InputScaler scaler;
  std::vector<float> zeros(size_t(n) * (kObs + kAct), 0.0f);
  scaler.fit(zeros.data(), n, kObs + kAct);  // identity: mean 0, std 1
  std::vector<float> starts(size_t(n) * kObs, 0.0f);
  mbpo::ModelRollout rollout(task);
  mbpo::RolloutStats stats;
  sdk::Rng rng(2);
  rollout.run(ens, scaler, elites, starts.data(), n, length, /*deterministic=*/true, max_disagreement,
              [](const float*, uint32_t m, float* a) { std::fill(a, a + m * kAct, 0.5f); },
              [&](const mbpo::TrajectoryOut& t) {
                out.next_obs.emplace_back(t.next_obs, t.next_obs + t.n * kObs);
                out.reward.emplace_back(t.reward, t.reward + t.n);
                out.mask.emplace_back(t.mask, t.mask + t.n);
              },
              rng, stats);
  return stats;
}

mbpo::RolloutTask sparse_task() {
  mbpo::RolloutTask t;
  t.obs_dim = kObs;
  t.act_dim = kAct;
  t.reward_levels = {-1.0f, 0.0f};
  t.level_terminal = {0, 1};  // 0 is the goal: it ends the episode
  return t;
}

}  // namespace

TEST_CASE("rollout: a predicted terminal ends the trajectory after that step, with mask 0", "[mbpo][rollout]") {
  auto ens = constant_ensemble(1, {0.1f}, -0.2f);  // nearest level 0: terminal
  Collected c;
  const auto s = roll(ens, sparse_task(), {0}, 4, 5, 0.0f, c);
  REQUIRE(c.mask.size() == 4);
  for (size_t i = 0; i < 4; ++i) {
    CHECK(c.mask[i] == std::vector<float>{0.0f});
    CHECK(c.reward[i][0] == Approx(-0.2));
  }
  CHECK(s.terminal == 4);
  CHECK(s.transitions == 4);
}

TEST_CASE("rollout: a non-terminal level runs the whole length, states moving by the mean", "[mbpo][rollout]") {
  auto ens = constant_ensemble(1, {0.1f}, -0.9f);  // nearest level -1: goes on
  Collected c;
  const auto s = roll(ens, sparse_task(), {0}, 3, 5, 0.0f, c);
  REQUIRE(c.mask.size() == 3);
  CHECK(c.mask[0] == std::vector<float>(5, 1.0f));
  CHECK(c.next_obs[0][2 * 4] == Approx(0.5));  // five steps of 0.1
  CHECK(s.transitions == 15);
  CHECK(s.terminal == 0);
  CHECK(s.alive == std::vector<int64_t>(5, 3));
}

TEST_CASE("rollout, obs_bounds cut: a state outside the declared bounds is not stored and ends the trajectory",
          "[mbpo][rollout]") {
  auto ens = constant_ensemble(1, {0.1f}, -1.0f);
  auto task = sparse_task();
  task.obs_low = {-0.25f, -0.25f};
  task.obs_high = {0.25f, 0.25f};
  task.clip_to_bounds = false;
  Collected c;
  const auto s = roll(ens, task, {0}, 2, 5, 0.0f, c);
  REQUIRE(c.mask.size() == 2);
  CHECK(c.mask[0].size() == 2);  // 0.1 and 0.2 are inside; 0.3 is not
  CHECK(s.cut_invalid == 2);
}

TEST_CASE("rollout, obs_bounds clip: a state outside the bounds is clamped into them and the rollout goes on",
          "[mbpo][rollout]") {
  auto ens = constant_ensemble(1, {0.1f}, -1.0f);
  auto task = sparse_task();
  task.obs_low = {-0.25f, -0.25f};
  task.obs_high = {0.25f, 0.25f};
  Collected c;
  const auto s = roll(ens, task, {0}, 2, 5, 0.0f, c);
  REQUIRE(c.mask.size() == 2);
  REQUIRE(c.next_obs[0].size() == 5 * 2);
  CHECK(c.next_obs[0][2 * 2] == Approx(0.25));  // 0.3 clamped
  CHECK(c.next_obs[0][2 * 4] == Approx(0.25));
  CHECK(s.cut_invalid == 0);
  CHECK(s.clipped == 2 * 3);  // steps 3, 4 and 5 of both
}

TEST_CASE("rollout: disagreement is the elites' spread, and past the threshold the step is cut", "[mbpo][rollout]") {
  auto ens = constant_ensemble(3, {0.1f, 0.3f, 5.0f}, -1.0f);  // member 2 is not an elite
  Collected loose, tight;
  const auto s = roll(ens, sparse_task(), {0, 1}, 2, 3, 0.0f, loose);
  // Two elites predicting 0.1 and 0.3: population std 0.1 in every entry.
  CHECK(s.disagreement_sum[0] / double(s.alive[0]) == Approx(0.1).epsilon(1e-4));
  CHECK(s.cut_disagreement == 0);
  CHECK(loose.mask.size() == 2);
  const auto t = roll(ens, sparse_task(), {0, 1}, 2, 3, 0.05f, tight);
  CHECK(t.cut_disagreement == 2);
  CHECK(tight.mask.empty());  // cut before the first step: nothing to append
}
