// Per-dimension running mean and standard deviation of the real data SIG trains on, used to
// standardise network inputs, x_std = (x - mean) / max(std, floor). Every training batch is a
// uniform sample of the real buffer, so the running moments over all batches track the buffer's
// (older data weighs a little more, as it was sampled more often).
#pragma once

#include <siglab/base/bytes.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace siglab::sig {

class Standardizer {
 public:
  Standardizer() = default;
  Standardizer(int dim, float std_floor);

  int dim() const { return dim_; }
  // Merges n rows (n x dim, row-major) into the moments (Chan et al.'s pairwise update).
  void observe(const float* rows, int n);
  // mean and divisor of dimension i (divisor = max(std, floor); 1 before any data).
  float mean(int i) const { return mean_f_[i]; }
  float scale(int i) const { return scale_f_[i]; }
  double count() const { return count_; }

  // out (dim) = standardised x (dim).
  void apply(const float* x, float* out) const {
    for (int i = 0; i < dim_; ++i) out[i] = (x[i] - mean_f_[i]) / scale_f_[i];
  }

  void save(nn::ByteWriter& w) const;
  void load(nn::ByteReader& r);

 private:
  void refresh();

  int dim_ = 0;
  float floor_ = 0.0f;
  double count_ = 0.0;
  std::vector<double> mean_, m2_;      // (dim) running moments
  std::vector<float> mean_f_, scale_f_;  // (dim) what apply() uses
};

}  // namespace siglab::sig
