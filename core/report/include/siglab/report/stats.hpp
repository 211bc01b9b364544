// Statistics for the report: mean and standard error over seeds, debiased exponential smoothing,
// and rliable's aggregates (Agarwal et al. 2021): the interquartile mean, stratified bootstrap
// percentile intervals and performance profiles. Written to match rliable / scipy numerically.
#pragma once

#include <cstdint>
#include <vector>

namespace siglab::report {

double mean(const std::vector<double>& x);    // NaN for an empty list
// Standard error of the mean, sample standard deviation (ddof = 1) / sqrt(n); NaN for n < 2,
// as v_curve gives NULL there.
double stderr_of_mean(const std::vector<double>& x);

// TensorBoard's smoothing: s_t = w*s_{t-1} + (1-w)*x_t from s_0 = 0, reported as s_t / (1 - w^t)
// so that the first points are not pulled towards 0. w = 0 returns x unchanged; w in [0, 1).
// A NaN point is passed through as NaN and leaves the state untouched.
std::vector<double> ema_debiased(const std::vector<double>& x, double w);

// scipy.stats.trim_mean(x, 0.25): the mean after cutting floor(n/4) values from each end.
double iqm(std::vector<double> x);

// numpy.percentile(x, q) with its default linear interpolation, q in [0, 100].
double percentile(std::vector<double> x, double q);

// One list of scores per stratum (task); every stratum must be non-empty.
using Strata = std::vector<std::vector<double>>;

// rliable's StratifiedBootstrap (task_bootstrap=False): each replicate resamples the runs of every
// task with replacement, independently, and applies the statistic to all of them together.
// Reproducible: the same seed gives the same replicates on every platform (siglab's xoshiro Rng).
using Statistic = double (*)(std::vector<double>);
std::vector<double> stratified_bootstrap(const Strata& strata, Statistic statistic, int resamples,
                                         uint64_t seed);

struct Interval {
  double point = 0, lo = 0, hi = 0;  // the statistic on the data, and the percentile interval
};
// Point estimate and the (100 - level)/2, (100 + level)/2 percentiles of the bootstrap replicates.
Interval bootstrap_interval(const Strata& strata, Statistic statistic, int resamples, uint64_t seed,
                            double level = 95.0);

// Performance profile: for each tau, the fraction of all scores >= tau (the rule; rliable's
// run_score_deviation uses a strict >, which never counts a perfect score at tau = 1).
std::vector<double> performance_profile(const std::vector<double>& scores, const std::vector<double>& taus);
// The same with a stratified-bootstrap band: lo/hi per tau (point = the profile itself).
std::vector<Interval> performance_profile_band(const Strata& strata, const std::vector<double>& taus,
                                               int resamples, uint64_t seed, double level = 95.0);

std::vector<double> flatten(const Strata& strata);

}  // namespace siglab::report
