// Curves over seeds: each run's series smoothed on its own (never in storage, and before
// averaging, as experiment-tracking.md section 4.1 recommends), then mean and standard error across
// the runs at each timestep they share. Unsmoothed, this is exactly v_curve.
#pragma once

#include <siglab/report/data.hpp>

#include <vector>

namespace siglab::report {

struct SeriesStats {
  std::vector<double> t, mean, se, lo, hi;  // lo/hi = mean -/+ se (NaN where n < 2)
  std::vector<int> n;                       // runs contributing at each t
  int64_t not_finite = 0;                   // NaN or +-Inf points skipped (a plot says how many)
};

// One series per run. smooth = the debiased EMA weight (0 = none). NaN and +-Inf values are
// skipped before smoothing (one -Inf would otherwise blank every later point) and counted.
SeriesStats aggregate(const std::vector<std::vector<Point>>& runs, double smooth);

}  // namespace siglab::report
