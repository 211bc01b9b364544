// MBPO's training protocol: early stopping on a synthetic plateau, elites by holdout score, the
// best weights kept, and the rollout-length schedule at its corner epochs.
#include "ensemble_training.hpp"
#include "rollout_schedule.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace siglab;

TEST_CASE("early stopping: stops after patience + 1 epochs in a row without a 1% improvement", "[mbpo][training]") {
  mbpo::EarlyStopping s(2, /*patience=*/3, /*improvement=*/0.01);
  // Member 0 improves for three epochs, then moves by 0.5% (below the 1% that counts) and stays;
  // member 1 only ever gets worse after its first score.
  const std::vector<std::vector<double>> epochs = {
      {1.0, 2.0}, {0.8, 2.1}, {0.6, 2.2}, {0.598, 2.3}, {0.597, 2.2}, {0.5965, 2.1}, {0.596, 2.05}};
  std::vector<bool> stopped;
  for (const auto& e : epochs) {
    const auto improved = s.observe(e);
    stopped.push_back(s.stop());
    if (&e == &epochs[0]) CHECK(improved == std::vector<int>{0, 1});  // the first score is always a best
    if (&e == &epochs[1]) CHECK(improved == std::vector<int>{0});
  }
  // Epochs 4..7 improve nobody: after the 4th such epoch (patience 3 exceeded) it stops.
  CHECK(stopped == std::vector<bool>{false, false, false, false, false, false, true});
  CHECK(s.best()[0] == 0.6);
  CHECK(s.best()[1] == 2.0);
}

TEST_CASE("early stopping: one member improving resets the count", "[mbpo][training]") {
  mbpo::EarlyStopping s(2, 1, 0.01);
  s.observe(std::vector<double>{1.0, 1.0});
  s.observe(std::vector<double>{1.0, 1.0});
  CHECK_FALSE(s.stop());
  s.observe(std::vector<double>{1.0, 0.5});  // member 1 improves
  s.observe(std::vector<double>{1.0, 0.5});
  CHECK_FALSE(s.stop());
  s.observe(std::vector<double>{1.0, 0.5});
  CHECK(s.stop());
}

TEST_CASE("elites are the members with the lowest scores", "[mbpo][training]") {
  const std::vector<double> scores = {0.5, 0.1, 0.9, 0.1, 0.3, 2.0, 0.2};
  CHECK(mbpo::pick_elites(scores, 5) == std::vector<int>{1, 3, 6, 4, 0});
  CHECK(mbpo::pick_elites(scores, 1) == std::vector<int>{1});
  CHECK(mbpo::pick_elites(scores, 9).size() == 7);
}

TEST_CASE("train_ensemble: members keep their best weights, elites are the best holdout scores", "[mbpo][training]") {
  sdk::Rng rng(9);
  mbpo::EnsembleOptions o;
  o.in = 3;
  o.out = 2;
  o.hidden = {16, 16};
  o.members = 5;
  o.weight_decay = {1e-4f, 1e-4f, 1e-4f};
  mbpo::GaussianEnsemble ens(o, rng);
  auto make = [&](int n, std::vector<float>& x, std::vector<float>& y) {
    x.resize(size_t(n * 3));
    y.resize(size_t(n * 2));
    for (int i = 0; i < n; ++i) {
      for (int d = 0; d < 3; ++d) x[size_t(3 * i + d)] = float(2.0 + 3.0 * rng.normal());  // unstandardised
      y[size_t(2 * i)] = std::sin(0.3f * x[size_t(3 * i)]) + float(0.05 * rng.normal());
      y[size_t(2 * i + 1)] = 0.1f * x[size_t(3 * i + 1)] * x[size_t(3 * i + 2)] + float(0.05 * rng.normal());
    }
  };
  std::vector<float> x, y, hx, hy;
  make(600, x, y);
  make(150, hx, hy);
  mbpo::InputScaler scaler;
  mbpo::TrainingOptions t;
  t.batch_size = 64;
  t.patience = 3;
  t.elites = 3;
  t.improvement = 0.05;  // at 1% this small problem keeps improving for hundreds of epochs
  t.max_epochs = 200;
  const auto r = mbpo::train_ensemble(ens, scaler, x, y, hx, hy, t, rng);
  INFO("epochs " << r.epochs << ", elite mse " << r.elite_mse);
  CHECK(r.epochs > 3);
  CHECK(r.epochs < 200);  // early stopping ended it, not the cap
  REQUIRE(r.holdout_mse.size() == 5);
  // The weights each member ends with are the ones its best score was measured on.
  std::vector<float> hs(hx.size());
  scaler.apply(hx.data(), 150, hs.data());
  std::vector<double> now(5);
  for (int m = 0; m < 5; ++m) {
    now[size_t(m)] = ens.mse(m, nn::batch_view(hs.data(), 3, 150), nn::batch_view(hy.data(), 2, 150));
    CHECK(now[size_t(m)] == Approx(r.holdout_mse[size_t(m)]).epsilon(1e-5));
  }
  CHECK(r.elites == mbpo::pick_elites(now, 3));
  // It learned: far below the targets' variance (about 0.25 and 0.4).
  CHECK(r.elite_mse < 0.05);
  // The scaler is the training inputs' own.
  CHECK(scaler.mean()[0] == Approx(2.0).margin(0.4));
  CHECK(scaler.scale()[0] == Approx(3.0).epsilon(0.15));
}

TEST_CASE("rollout length schedule at its corner epochs", "[mbpo][schedule]") {
  const std::array<int64_t, 4> hopper = {20, 150, 1, 15};
  CHECK(mbpo::rollout_length(hopper, 0) == 1);
  CHECK(mbpo::rollout_length(hopper, 20) == 1);    // up to start_epoch: min_length
  CHECK(mbpo::rollout_length(hopper, 21) == 1);    // 1 + 14/130, truncated
  CHECK(mbpo::rollout_length(hopper, 85) == 8);    // halfway: 1 + 7
  CHECK(mbpo::rollout_length(hopper, 149) == 14);  // 1 + 14 * 129/130 = 14.89, truncated
  CHECK(mbpo::rollout_length(hopper, 150) == 15);  // end_epoch: max_length
  CHECK(mbpo::rollout_length(hopper, 10000) == 15);
  const std::array<int64_t, 4> fixed = {5, 5, 3, 7};  // start = end: a step at start_epoch
  CHECK(mbpo::rollout_length(fixed, 5) == 3);
  CHECK(mbpo::rollout_length(fixed, 6) == 7);
}
