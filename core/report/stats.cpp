#include <siglab/report/stats.hpp>

#include <siglab/sdk/random.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace siglab::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One stratified replicate into out: n_s draws with replacement from each stratum s, in order.
void resample(const Strata& strata, sdk::Rng& rng, std::vector<double>& out) {
  out.clear();
  for (const auto& s : strata)
    for (size_t i = 0; i < s.size(); ++i) out.push_back(s[rng.below(s.size())]);
}

void check_strata(const Strata& strata, int resamples) {
  if (strata.empty()) throw std::invalid_argument("bootstrap: no strata");
  for (const auto& s : strata)
    if (s.empty()) throw std::invalid_argument("bootstrap: an empty stratum");
  if (resamples < 1) throw std::invalid_argument("bootstrap: resamples must be >= 1");
}

}  // namespace

double mean(const std::vector<double>& x) {
  if (x.empty()) return kNaN;
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double stderr_of_mean(const std::vector<double>& x) {
  const size_t n = x.size();
  if (n < 2) return kNaN;
  const double m = mean(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(n - 1) / static_cast<double>(n));
}

std::vector<double> ema_debiased(const std::vector<double>& x, double w) {
  if (!(w >= 0.0 && w < 1.0)) throw std::invalid_argument("smoothing weight must be in [0, 1)");
  std::vector<double> out(x.size(), kNaN);
  double s = 0.0, w_pow = 1.0;  // w_pow = w^t after t valid points
  for (size_t i = 0; i < x.size(); ++i) {
    if (std::isnan(x[i])) continue;
    s = w * s + (1.0 - w) * x[i];
    w_pow *= w;
    out[i] = s / (1.0 - w_pow);
  }
  return out;
}

double iqm(std::vector<double> x) {
  if (x.empty()) return kNaN;
  std::sort(x.begin(), x.end());
  const size_t cut = x.size() / 4;  // floor(0.25 n), as scipy's trim_mean
  double sum = 0.0;
  for (size_t i = cut; i < x.size() - cut; ++i) sum += x[i];
  return sum / static_cast<double>(x.size() - 2 * cut);
}

double percentile(std::vector<double> x, double q) {
  if (x.empty()) return kNaN;
  std::sort(x.begin(), x.end());
  const double pos = q / 100.0 * static_cast<double>(x.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(pos));
  const size_t above = std::min(below + 1, x.size() - 1);
  const double frac = pos - static_cast<double>(below);
  return x[below] + (x[above] - x[below]) * frac;
}

std::vector<double> flatten(const Strata& strata) {
  std::vector<double> all;
  for (const auto& s : strata) all.insert(all.end(), s.begin(), s.end());
  return all;
}

std::vector<double> stratified_bootstrap(const Strata& strata, Statistic statistic, int resamples,
                                         uint64_t seed) {
  check_strata(strata, resamples);
  sdk::Rng rng(seed);
  std::vector<double> replicates, sample;
  replicates.reserve(static_cast<size_t>(resamples));
  for (int r = 0; r < resamples; ++r) {
    resample(strata, rng, sample);
    replicates.push_back(statistic(sample));
  }
  return replicates;
}

Interval bootstrap_interval(const Strata& strata, Statistic statistic, int resamples, uint64_t seed,
                            double level) {
  const auto replicates = stratified_bootstrap(strata, statistic, resamples, seed);
  return {statistic(flatten(strata)), percentile(replicates, (100.0 - level) / 2.0),
          percentile(replicates, (100.0 + level) / 2.0)};
}

std::vector<double> performance_profile(const std::vector<double>& scores, const std::vector<double>& taus) {
  std::vector<double> out;
  out.reserve(taus.size());
  for (double tau : taus) {
    const auto n = std::count_if(scores.begin(), scores.end(), [tau](double s) { return s >= tau; });
    out.push_back(scores.empty() ? kNaN : static_cast<double>(n) / static_cast<double>(scores.size()));
  }
  return out;
}

std::vector<Interval> performance_profile_band(const Strata& strata, const std::vector<double>& taus,
                                               int resamples, uint64_t seed, double level) {
  check_strata(strata, resamples);
  sdk::Rng rng(seed);
  // replicates[k][r]: the profile at taus[k] in replicate r.
  std::vector<std::vector<double>> replicates(taus.size());
  std::vector<double> sample;
  for (int r = 0; r < resamples; ++r) {
    resample(strata, rng, sample);
    const auto profile = performance_profile(sample, taus);
    for (size_t k = 0; k < taus.size(); ++k) replicates[k].push_back(profile[k]);
  }
  const auto point = performance_profile(flatten(strata), taus);
  std::vector<Interval> out;
  for (size_t k = 0; k < taus.size(); ++k)
    out.push_back({point[k], percentile(replicates[k], (100.0 - level) / 2.0),
                   percentile(replicates[k], (100.0 + level) / 2.0)});
  return out;
}

}  // namespace siglab::report
