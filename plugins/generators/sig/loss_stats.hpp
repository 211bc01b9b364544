// mu_t and sigma_t of eq. 13: the running mean and population standard deviation of L_ssg over
// every timestep since the start (Welford's update, exact in double), or, as an option, over the
// last `window` timesteps.
#pragma once

#include <siglab/base/bytes.hpp>

#include <cstdint>
#include <vector>

namespace siglab::sig {

class LossStats {
 public:
  explicit LossStats(int64_t window = 0) : window_(window) {}

  void add(double loss);
  int64_t count() const { return count_; }  // values the statistics cover
  double mean() const { return mean_; }
  double stddev() const;

  void save(nn::ByteWriter& w) const;
  void load(nn::ByteReader& r);

 private:
  int64_t window_;
  int64_t count_ = 0;
  double mean_ = 0.0, m2_ = 0.0;
  std::vector<double> ring_;  // windowed mode: the last `window` values
  int64_t next_ = 0;          // ring slot of the next value
};

}  // namespace siglab::sig
