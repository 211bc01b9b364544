// core/report/stats: values worked out by hand or with scipy/numpy, and the bootstrap against a
// direct re-computation with the same seed.
#include <catch2/catch.hpp>

#include <siglab/report/stats.hpp>

#include <siglab/sdk/random.hpp>

#include <cmath>

using namespace siglab::report;
using Catch::Detail::Approx;

TEST_CASE("IQM is scipy's trim_mean(x, 0.25)", "[report][stats]") {
  CHECK(iqm({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}) == Approx(4.5));  // cuts 2 from each end: mean of 2..7
  CHECK(iqm({8, 1, 7, 2, 6, 3, 5, 4}) == Approx(4.5));        // unsorted input; mean of 3, 4, 5, 6
  CHECK(iqm({1, 2, 3, 4, 100}) == Approx(3.0));               // floor(5/4) = 1 cut: the outlier goes
  CHECK(iqm({1, 2, 3}) == Approx(2.0));                       // nothing cut below n = 4
  CHECK(iqm({0.0, 0.0, 1.0, 1.0}) == Approx(0.5));
  CHECK(std::isnan(iqm({})));
}

TEST_CASE("percentile interpolates linearly like numpy's default", "[report][stats]") {
  CHECK(percentile({1, 2, 3, 4}, 25) == Approx(1.75));
  CHECK(percentile({4, 3, 2, 1}, 50) == Approx(2.5));
  CHECK(percentile({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 97.5) == Approx(9.75));
  CHECK(percentile({7}, 2.5) == 7);
}

TEST_CASE("mean and standard error over seeds (ddof = 1)", "[report][stats]") {
  CHECK(mean({1, 2, 3, 4}) == Approx(2.5));
  CHECK(stderr_of_mean({1, 2, 3, 4}) == Approx(std::sqrt(5.0 / 3.0 / 4.0)));
  CHECK(std::isnan(stderr_of_mean({1})));  // as v_curve: no band from one seed
}

TEST_CASE("debiased EMA is TensorBoard's smoothing", "[report][stats]") {
  const auto flat = ema_debiased({2, 2, 2}, 0.9);
  for (double v : flat) CHECK(v == Approx(2.0));  // the debiasing removes the pull towards 0
  const auto s = ema_debiased({0, 1}, 0.5);
  CHECK(s[0] == Approx(0.0));
  CHECK(s[1] == Approx(0.5 / 0.75));  // (0.5*0 + 0.5*1) / (1 - 0.5^2)
  CHECK(ema_debiased({3, 1, 4}, 0.0) == std::vector<double>{3, 1, 4});
  const auto gap = ema_debiased({1, std::nan(""), 3}, 0.5);
  CHECK(std::isnan(gap[1]));
  CHECK(gap[2] == Approx((0.25 * 1 + 0.5 * 3) / 0.75));  // the NaN point does not advance the state
  CHECK_THROWS(ema_debiased({1}, 1.0));
}

TEST_CASE("stratified bootstrap: reproducible, equal to a direct computation, interval around the IQM",
          "[report][stats]") {
  const Strata strata = {{0.1, 0.4, 0.35, 0.8, 0.9}, {0.2, 0.25, 0.3}, {1.0, 0.0, 0.5, 0.55}};
  const auto a = stratified_bootstrap(strata, iqm, 2000, 42);
  CHECK(a == stratified_bootstrap(strata, iqm, 2000, 42));
  CHECK(a != stratified_bootstrap(strata, iqm, 2000, 43));

  // The same replicates written out: every task resampled on its own, with replacement.
  siglab::sdk::Rng rng(42);
  std::vector<double> direct;
  for (int r = 0; r < 2000; ++r) {
    std::vector<double> sample;
    for (const auto& s : strata)
      for (size_t i = 0; i < s.size(); ++i) sample.push_back(s[rng.below(s.size())]);
    direct.push_back(iqm(sample));
  }
  CHECK(a == direct);

  const Interval ci = bootstrap_interval(strata, iqm, 2000, 42);
  CHECK(ci.point == Approx(iqm(flatten(strata))));
  CHECK(ci.lo == Approx(percentile(direct, 2.5)));
  CHECK(ci.hi == Approx(percentile(direct, 97.5)));
  CHECK(ci.lo <= ci.point);
  CHECK(ci.point <= ci.hi);
  CHECK(ci.lo < ci.hi);

  const Interval constant = bootstrap_interval({{0.5, 0.5}, {0.5}}, iqm, 200, 1);
  CHECK(constant.lo == 0.5);
  CHECK(constant.hi == 0.5);
  CHECK_THROWS(stratified_bootstrap({{1.0}, {}}, iqm, 10, 1));
}

TEST_CASE("performance profile: the fraction of scores at or above tau, with a bootstrap band", "[report][stats]") {
  CHECK(performance_profile({0, 0.5, 1}, {0, 0.5, 1, 1.01}) == std::vector<double>{1, 2.0 / 3, 1.0 / 3, 0});
  const auto band = performance_profile_band({{0, 0.5}, {1, 1}}, {0, 0.75}, 500, 7);
  REQUIRE(band.size() == 2);
  CHECK(band[0].point == 1);
  CHECK(band[0].lo == 1);  // every resample has all scores >= 0
  CHECK(band[1].point == Approx(0.5));
  CHECK(band[1].lo <= 0.5);
  CHECK(band[1].hi >= 0.5);
}
