#include <siglab/report/curves.hpp>

#include <siglab/report/stats.hpp>

#include <cmath>
#include <map>

namespace siglab::report {

SeriesStats aggregate(const std::vector<std::vector<Point>>& runs, double smooth) {
  std::map<int64_t, std::vector<double>> at;
  SeriesStats s;
  for (const auto& run : runs) {
    std::vector<double> v;
    std::vector<int64_t> t;
    for (const auto& p : run) {
      if (!std::isfinite(p.value)) {
        ++s.not_finite;
        continue;
      }
      v.push_back(p.value);
      t.push_back(p.timestep);
    }
    if (smooth > 0) v = ema_debiased(v, smooth);
    for (size_t i = 0; i < v.size(); ++i)
      if (!std::isnan(v[i])) at[t[i]].push_back(v[i]);
  }
  for (const auto& [t, values] : at) {
    const double m = mean(values), se = stderr_of_mean(values);
    s.t.push_back(static_cast<double>(t));
    s.mean.push_back(m);
    s.se.push_back(se);
    s.lo.push_back(m - se);
    s.hi.push_back(m + se);
    s.n.push_back(static_cast<int>(values.size()));
  }
  return s;
}

}  // namespace siglab::report
