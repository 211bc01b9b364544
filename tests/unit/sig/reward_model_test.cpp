// RIM's two forms: the levels classifier's cross-entropy gradient against central differences,
// and on a synthetic sparse task (about 2% goal and 2% collision transitions) the classifier finds
// both rare levels on held-out data while the paper's L1 regression finds neither.
#include <catch2/catch.hpp>

#include "holdout.hpp"
#include "reward_filter.hpp"
#include "reward_model.hpp"
#include "sig_fakes.hpp"
#include "sparse_rim_task.hpp"
#include "ssg.hpp"

#include <cmath>
#include <vector>

using namespace siglab;
using sig::RewardModel;
using sig::RimKind;
using sig::RimOptions;

namespace {

const std::vector<float>& kLevels = test::kSparseLevels;  // collision, step, goal (Navigation's)

}  // namespace

TEST_CASE("the levels classifier's gradient matches finite differences", "[sig][rim][gradient]") {
  RimOptions o;
  o.kind = RimKind::levels;
  o.levels = kLevels;
  o.hidden = {5, 4};
  sdk::Rng rng(4);
  RewardModel rim(o, 3, rng);
  const int n = 9;
  nn::Tensor x(3, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < 3; ++i) x.data()[size_t(j) * x.ld() + i] = float(rng.normal(0.0, 1.0));
  std::vector<float> reward;
  for (int j = 0; j < n; ++j) reward.push_back(kLevels[size_t(j % 3)]);
  rim.observe_labels(reward.data(), n);
  rim.observe_labels(reward.data(), 2);  // unequal counts: the class weights differ from 1
  rim.compute(x.cmap(), reward.data(), n, true);
  const std::vector<float> analytic(rim.net().grads().begin(), rim.net().grads().end());
  auto p = rim.net().params();
  const float h = 1e-3f;
  double max_abs = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const float keep = p[i];
    p[i] = keep + h;
    const double up = rim.compute(x.cmap(), reward.data(), n, false).objective;
    p[i] = keep - h;
    const double down = rim.compute(x.cmap(), reward.data(), n, false).objective;
    p[i] = keep;
    const double fd = (up - down) / (2.0 * h);
    max_abs = std::max(max_abs, std::abs(fd));
    INFO("parameter " << i);
    CHECK(analytic[i] == Approx(fd).margin(1e-3).epsilon(2e-2));
  }
  CHECK(max_abs > 1e-3);
}

TEST_CASE("RIM levels reports L_R in reward units: |r - level of the top class|", "[sig][rim]") {
  RimOptions o;
  o.kind = RimKind::levels;
  o.levels = kLevels;
  o.hidden = {2};
  sdk::Rng rng(1);
  RewardModel rim(o, 1, rng);
  for (float& w : rim.net().params()) w = 0.0f;
  rim.net().layers()[1].bias(rim.net().params().data())(1) = 5.0f;  // always says -1
  nn::Tensor x(1, 3);
  const std::vector<float> reward{-1.0f, 0.0f, -100.0f};
  const auto L = rim.compute(x.cmap(), reward.data(), 3, false);
  CHECK(L.l_r == Approx((0.0 + 1.0 + 99.0) / 3.0));
  std::vector<float> probs(3 * 3);
  rim.predict(x.cmap(), 3, probs.data());
  CHECK(probs[1] == Approx(std::exp(5.0) / (std::exp(5.0) + 2.0)));
  CHECK(probs[0] + probs[1] + probs[2] == Approx(1.0));
}

TEST_CASE("an L1 task without levels refuses rim = levels with a message naming the fix", "[sig][rim]") {
  RimOptions o;
  o.kind = RimKind::levels;
  sdk::Rng rng(1);
  CHECK_THROWS_WITH(RewardModel(o, 3, rng), Catch::Contains("rim = \"l1\""));
}

TEST_CASE("on ~2% goal and ~2% collision data, levels recovers both rare levels and l1 neither",
          "[sig][rim]") {
  const test::SparseData train = test::make_sparse_data(20000, 0.02f, 1), held = test::make_sparse_data(10000, 0.02f, 2);
  int collisions = 0, goals = 0;
  for (float r : train.reward) {
    collisions += r == -100.0f;
    goals += r == 0.0f;
  }
  CHECK(double(collisions) / train.n == Approx(0.02).margin(0.005));
  CHECK(double(goals) / train.n == Approx(0.02).margin(0.005));

  // The defaults: balanced weights, confidence 0.9.
  const auto levels = test::train_sparse_rim(sig::RimKind::levels, sig::RimWeights::balanced, 0.9f, train, held);
  INFO("levels recall: collision " << levels.recall[0] << ", goal " << levels.recall[2]);
  CHECK(levels.recall[0] >= 0.9);
  CHECK(levels.recall[2] >= 0.9);

  const auto l1 = test::train_sparse_rim(sig::RimKind::l1, sig::RimWeights::balanced, 0.01f, train, held);
  INFO("l1 recall: collision " << l1.recall[0] << ", goal " << l1.recall[2]);
  CHECK(l1.recall[0] < 0.1);
  CHECK(l1.recall[2] < 0.1);
  CHECK(l1.recall[1] > 0.8);  // it does fit the common level (most predictions within eps0 of -1)
}
