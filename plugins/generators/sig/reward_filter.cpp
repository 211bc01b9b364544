#include "reward_filter.hpp"

#include <cmath>
#include <stdexcept>

namespace siglab::sig {

RewardFilter::RewardFilter(std::vector<float> levels, std::vector<uint8_t> terminal, float eps0)
    : levels_(std::move(levels)), terminal_(std::move(terminal)), eps0_(eps0) {
  terminal_.resize(levels_.size(), 0);
}

FilteredReward RewardFilter::apply(float predicted) const {
  if (levels_.empty()) return {std::isfinite(predicted), predicted, false};
  FilteredReward out{false, predicted, false};
  float best = 0.0f;
  for (size_t i = 0; i < levels_.size(); ++i) {
    const float d = std::abs(predicted - levels_[i]);
    // Closed interval [level - eps0, level + eps0], as eq. 8 writes it.
    if (d <= eps0_ && (!out.certain || d < best)) {
      out = {true, levels_[i], terminal_[i] != 0};
      best = d;
    }
  }
  return out;
}

}  // namespace siglab::sig
