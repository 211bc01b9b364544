#include "standardizer.hpp"

#include <algorithm>
#include <cmath>

namespace siglab::sig {

Standardizer::Standardizer(int dim, float std_floor)
    : dim_(dim), floor_(std_floor), mean_(dim, 0.0), m2_(dim, 0.0), mean_f_(dim, 0.0f), scale_f_(dim, 1.0f) {}

void Standardizer::observe(const float* rows, int n) {
  if (n <= 0) return;
  for (int i = 0; i < dim_; ++i) {
    // Batch moments, then the pairwise merge with the running ones.
    double sum = 0.0;
    for (int k = 0; k < n; ++k) sum += rows[size_t(k) * dim_ + i];
    const double batch_mean = sum / n;
    double batch_m2 = 0.0;
    for (int k = 0; k < n; ++k) {
      const double d = rows[size_t(k) * dim_ + i] - batch_mean;
      batch_m2 += d * d;
    }
    const double total = count_ + n;
    const double delta = batch_mean - mean_[i];
    mean_[i] += delta * n / total;
    m2_[i] += batch_m2 + delta * delta * count_ * n / total;
  }
  count_ += n;
  refresh();
}

void Standardizer::refresh() {
  for (int i = 0; i < dim_; ++i) {
    mean_f_[i] = float(mean_[i]);
    const double sd = count_ > 0 ? std::sqrt(m2_[i] / count_) : 1.0;
    scale_f_[i] = std::max(float(sd), floor_);
    if (!(scale_f_[i] > 0.0f)) scale_f_[i] = 1.0f;  // floor 0 and a constant dimension
  }
}

void Standardizer::save(nn::ByteWriter& w) const {
  w.put(count_);
  w.put_array(std::span<const double>(mean_));
  w.put_array(std::span<const double>(m2_));
}

void Standardizer::load(nn::ByteReader& r) {
  count_ = r.get<double>();
  r.get_array(std::span<double>(mean_));
  r.get_array(std::span<double>(m2_));
  refresh();
}

}  // namespace siglab::sig
