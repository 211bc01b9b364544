// SII: H_sig and R_sig (eqs. 11-12) at the corners, mu_t/sigma_t (eq. 13) against a direct
// computation, and the switch (eq. 14): exactly K consecutive qualifying timesteps.
#include <catch2/catch.hpp>

#include "sii.hpp"

#include <cmath>
#include <vector>

using siglab::sig::LossStats;
using siglab::sig::Sii;
using siglab::sig::SiiOptions;

TEST_CASE("H_sig and R_sig at L = 0, l0/2, l0 and above l0", "[sig][sii]") {
  const double l0 = 1.6;
  CHECK(Sii::horizon_for(0.0, l0, 100) == 100);
  CHECK(Sii::horizon_for(l0 / 2, l0, 100) == 50);
  CHECK(Sii::horizon_for(l0, l0, 100) == 0);
  CHECK(Sii::horizon_for(2 * l0, l0, 100) == 0);
  CHECK(Sii::horizon_for(l0 / 2, l0, 49) == 24);  // floor(24.5)
  CHECK(Sii::ratio_for(0.0, l0, 0.25f) == Approx(0.25));
  CHECK(Sii::ratio_for(l0 / 2, l0, 0.25f) == Approx(0.125));
  CHECK(Sii::ratio_for(l0, l0, 0.25f) == 0.0f);
  CHECK(Sii::ratio_for(3 * l0, l0, 0.25f) == 0.0f);
  // No usable l0: imagine nothing.
  CHECK(Sii::horizon_for(0.1, 0.0, 100) == 0);
  CHECK(Sii::ratio_for(0.1, std::nan(""), 0.25f) == 0.0f);
}

TEST_CASE("l0 is the first loss, horizon and ratio follow the latest loss", "[sig][sii]") {
  Sii sii(SiiOptions{50, 0.1f, 0.5, 0.2, 1000, 0});
  CHECK(sii.horizon() == 0);
  CHECK(sii.ratio() == 0.0f);
  CHECK(sii.observe(2.0));
  CHECK_FALSE(sii.observe(1.0));
  CHECK(*sii.l0() == 2.0);
  CHECK(sii.horizon() == 25);
  CHECK(sii.ratio() == Approx(0.05));
}

TEST_CASE("mu_t and sigma_t equal the direct mean and population std, over all steps or a window", "[sig][sii]") {
  std::vector<double> v;
  for (int i = 0; i < 500; ++i) v.push_back(1.0 / (1 + i) + 0.1 * std::sin(i));
  LossStats all, window(100);
  for (size_t t = 0; t < v.size(); ++t) {
    all.add(v[t]);
    window.add(v[t]);
    if (t % 37 != 0 && t + 1 != v.size()) continue;
    for (auto [stats, from] : {std::pair{&all, size_t(0)}, std::pair{&window, t + 1 > 100 ? t + 1 - 100 : 0}}) {
      double mean = 0;
      for (size_t i = from; i <= t; ++i) mean += v[i];
      mean /= double(t + 1 - from);
      double var = 0;
      for (size_t i = from; i <= t; ++i) var += (v[i] - mean) * (v[i] - mean);
      var /= double(t + 1 - from);
      CHECK(stats->count() == int64_t(t + 1 - from));
      CHECK(stats->mean() == Approx(mean).epsilon(1e-12));
      CHECK(stats->stddev() == Approx(std::sqrt(var)).epsilon(1e-9));
    }
  }
}

TEST_CASE("the switch fires exactly after K consecutive qualifying timesteps", "[sig][sii][switch]") {
  const int64_t K = 5;
  // Windowed stats of width 1 make mu_t = L_t and sigma_t = 0: each step qualifies iff L_t < eps.
  SiiOptions o{100, 0.1f, 0.5, 0.2, K, 1};

  SECTION("K in a row") {
    Sii sii(o);
    sii.observe(2.0);  // l0, does not qualify
    for (int64_t k = 1; k < K; ++k) {
      sii.observe(0.1);
      CHECK(sii.streak() == k);
      CHECK_FALSE(sii.switch_ready());
    }
    sii.observe(0.1);
    CHECK(sii.switch_ready());
    sii.observe(2.0);  // stays ready: the host switches once
    CHECK(sii.switch_ready());
  }
  SECTION("one failing step in between restarts the count") {
    Sii sii(o);
    sii.observe(2.0);
    for (int64_t k = 1; k < K; ++k) sii.observe(0.1);
    sii.observe(0.7);  // mu >= eps
    CHECK(sii.streak() == 0);
    for (int64_t k = 1; k < K; ++k) {
      sii.observe(0.1);
      CHECK_FALSE(sii.switch_ready());
    }
    sii.observe(0.1);
    CHECK(sii.switch_ready());
  }
  SECTION("sigma above tau fails a step too") {
    Sii sii(SiiOptions{100, 0.1f, 0.5, 0.2, 2, 2});
    sii.observe(0.0);
    sii.observe(0.45);  // window {0, 0.45}: mu 0.225, sigma 0.225 >= tau
    CHECK(sii.streak() == 0);
    sii.observe(0.45);  // {0.45, 0.45}: sigma 0
    sii.observe(0.45);
    CHECK(sii.switch_ready());
  }
  SECTION("over all steps (eq. 13), the early large losses must be outweighed first") {
    Sii sii(SiiOptions{100, 0.1f, 0.5, 0.2, 3, 0});
    sii.observe(1.0);
    int64_t t = 1;
    while (!sii.switch_ready() && t < 1000) {
      sii.observe(0.1);
      ++t;
    }
    // mu_t = (1 + 0.1 (t-1))/t < 0.5 from t = 3; sigma_t = 0.9 sqrt(t-1)/t < 0.2 from t = 20.
    // The condition first holds at t = 20, so K = 3 gives t = 22.
    CHECK(t == 22);
  }
}
