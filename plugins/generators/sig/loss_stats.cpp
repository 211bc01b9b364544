#include "loss_stats.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace siglab::sig {

void LossStats::add(double loss) {
  if (window_ <= 0) {
    ++count_;
    const double d = loss - mean_;
    mean_ += d / double(count_);
    m2_ += d * (loss - mean_);
    return;
  }
  // Window: keep the values and recompute (W is ~10^3; exact and simple beats a drifting sum).
  if (int64_t(ring_.size()) < window_) ring_.push_back(loss);
  else ring_[size_t(next_)] = loss;
  next_ = (next_ + 1) % window_;
  count_ = int64_t(ring_.size());
  double sum = 0.0;
  for (double v : ring_) sum += v;
  mean_ = sum / double(count_);
  m2_ = 0.0;
  for (double v : ring_) m2_ += (v - mean_) * (v - mean_);
}

double LossStats::stddev() const { return count_ > 0 ? std::sqrt(std::max(0.0, m2_ / double(count_))) : 0.0; }

void LossStats::save(nn::ByteWriter& w) const {
  w.put(count_);
  w.put(mean_);
  w.put(m2_);
  w.put(next_);
  w.put<uint64_t>(ring_.size());
  w.put_array(std::span<const double>(ring_));
}

void LossStats::load(nn::ByteReader& r) {
  count_ = r.get<int64_t>();
  mean_ = r.get<double>();
  m2_ = r.get<double>();
  next_ = r.get<int64_t>();
  ring_.assign(r.get<uint64_t>(), 0.0);
  r.get_array(std::span<double>(ring_));
}

}  // namespace siglab::sig
