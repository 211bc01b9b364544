// Finite divergence: a critic whose values leave every return the task can give (critic loss
// 1e13, Q -148,660 on a task whose returns lie within +-100) has failed as surely as one that
// went NaN, but nothing non-finite ever stops it. The watch compares the period means of the
// algorithm's "q/*" and "loss/*" scalars with what returns can reach.
#pragma once

#include <cmath>
#include <optional>
#include <set>
#include <string>

namespace siglab::run {

class DivergenceWatch {
 public:
  // factor: how far past the largest possible |return| a value may go before it counts.
  explicit DivergenceWatch(double factor) : factor_(factor) {}

  // |Q| bound: factor x max|r| / (1 - gamma), the largest discounted return times the margin.
  // max_abs_reward 0 (nothing seen yet) or factor 0 switch the watch off.
  static double q_bound(double factor, double max_abs_reward, double gamma) {
    return factor * max_abs_reward / std::max(1.0 - gamma, 1e-6);
  }

  // The bound a key's value is held to: |Q| for "q/*", its square for "loss/*" (losses are squared
  // errors in Q or near it), none for other keys.
  static std::optional<double> bound_for(const std::string& key, double q) {
    if (key.rfind("q/", 0) == 0) return q;
    if (key.rfind("loss/", 0) == 0) return q * q;
    return std::nullopt;
  }

  // The bound a value crossed, the first time its key crosses one; nullopt otherwise.
  std::optional<double> crossed(const std::string& key, double value, double max_abs_reward, double gamma) {
    if (!(factor_ > 0) || !(max_abs_reward > 0) || !std::isfinite(value) || reported_.count(key)) return std::nullopt;
    const auto bound = bound_for(key, q_bound(factor_, max_abs_reward, gamma));
    if (!bound || std::fabs(value) <= *bound) return std::nullopt;
    reported_.insert(key);
    return bound;
  }

 private:
  double factor_;
  std::set<std::string> reported_;
};

}  // namespace siglab::run
