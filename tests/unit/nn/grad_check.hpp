// Finite-difference gradient checks shared by the nn and algorithm tests.
//
// Central differences, with a kink detector: the forward and backward one-sided differences of a
// smooth function agree to h |f''|, while a ReLU kink (or the min of two critics) within h of the
// point makes them differ by up to the jump in slope, and bounds the central difference's error by
// half their gap. Entries where that bound exceeds half the tolerance are skipped and counted;
// everywhere else the analytic gradient must match within atol + rtol * |numeric|, with atol
// relative to the largest gradient checked. Tests bound the fraction skipped, so a check cannot
// pass by skipping everything.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <span>
#include <sstream>
#include <string>
#include <vector>

namespace siglab::test {

struct GradCheck {
  double h = 1e-2;
  double rtol = 2e-2;
  double atol_scale = 2e-3;  // atol = atol_scale * max |analytic|
  double kink_tol = 1.0;     // skip when |forward - backward| > kink_tol * tolerance
};

struct GradCheckResult {
  std::size_t checked = 0;
  std::size_t skipped = 0;
  std::size_t failed = 0;
  double worst = 0.0;  // largest |analytic - numeric| / (atol + rtol |numeric|) among the checked
  std::string first_failure;
  bool ok(double max_skip_fraction = 0.1) const {
    return failed == 0 && checked > 0 &&
           static_cast<double>(skipped) <= max_skip_fraction * static_cast<double>(checked + skipped);
  }
};

// x: the values to perturb (restored afterwards); analytic: dL/dx at x for the listed indices;
// loss: L at the current x.
inline GradCheckResult check_gradient(std::span<float> x, std::span<const float> analytic,
                                      const std::vector<std::size_t>& indices,
                                      const std::function<double()>& loss, const GradCheck& opt = {}) {
  GradCheckResult r;
  double gmax = 0.0;
  for (std::size_t i : indices) gmax = std::max(gmax, std::abs(static_cast<double>(analytic[i])));
  const double atol = std::max(opt.atol_scale * gmax, 1e-6);
  for (std::size_t i : indices) {
    const float saved = x[i];
    const double l0 = loss();
    x[i] = static_cast<float>(saved + opt.h);
    const double hp = static_cast<double>(x[i]) - saved;  // the step float actually took
    const double lp = loss();
    x[i] = static_cast<float>(saved - opt.h);
    const double hm = saved - static_cast<double>(x[i]);
    const double lm = loss();
    x[i] = saved;
    const double numeric = (lp - lm) / (hp + hm);
    const double asymmetry = std::abs((lp - l0) / hp - (l0 - lm) / hm);
    const double tol = atol + opt.rtol * std::abs(numeric);
    if (asymmetry > opt.kink_tol * tol) {
      ++r.skipped;
      continue;
    }
    ++r.checked;
    const double a = analytic[i];
    const double ratio = std::abs(a - numeric) / tol;
    r.worst = std::max(r.worst, ratio);
    if (ratio > 1.0) {
      if (r.failed++ == 0) {
        std::ostringstream s;
        s << "index " << i << ": analytic " << a << ", numeric " << numeric;
        r.first_failure = s.str();
      }
    }
  }
  return r;
}

inline std::vector<std::size_t> all_indices(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

}  // namespace siglab::test
