// Scalars reported during a log period, averaged per key when the period closes. Plugins report
// through siglab_host.report_scalar; the trainer reports its own the same way.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace siglab::run {

class MetricAccumulator {
 public:
  void add(const std::string& key, double value) {
    auto& [sum, count] = sums_[key];
    sum += value;
    ++count;
  }
  // Means of the period, in key order (deterministic), and a fresh period.
  std::vector<std::pair<std::string, double>> take_means() {
    std::vector<std::pair<std::string, double>> out;
    out.reserve(sums_.size());
    for (const auto& [key, sc] : sums_) out.emplace_back(key, sc.first / double(sc.second));
    sums_.clear();
    return out;
  }

 private:
  std::map<std::string, std::pair<double, long>> sums_;
};

}  // namespace siglab::run
