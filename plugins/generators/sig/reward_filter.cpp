#include "reward_filter.hpp"

#include <cmath>

namespace siglab::sig {

RewardFilter::RewardFilter(RimKind kind, std::vector<float> levels, std::vector<uint8_t> terminal, float threshold)
    : kind_(kind), levels_(std::move(levels)), terminal_(std::move(terminal)), threshold_(threshold) {
  terminal_.resize(levels_.size(), 0);
}

FilteredReward RewardFilter::apply(const float* rim_output) const {
  return kind_ == RimKind::levels && !levels_.empty() ? most_probable(rim_output) : snap(rim_output[0]);
}

FilteredReward RewardFilter::snap(float predicted) const {
  if (levels_.empty()) return {std::isfinite(predicted), predicted, false, -1};
  FilteredReward out{false, predicted, false, -1};
  float best = 0.0f;
  for (size_t i = 0; i < levels_.size(); ++i) {
    const float d = std::abs(predicted - levels_[i]);
    // Closed interval [level - eps0, level + eps0], as eq. 8 writes it.
    if (d <= threshold_ && (!out.certain || d < best)) {
      out = {true, levels_[i], terminal_[i] != 0, int(i)};
      best = d;
    }
  }
  return out;
}

FilteredReward RewardFilter::most_probable(const float* probs) const {
  size_t top = 0;
  for (size_t i = 1; i < levels_.size(); ++i)
    if (probs[i] > probs[top]) top = i;
  // NaN probabilities fail the comparison: uncertain, never a level.
  if (!(probs[top] >= threshold_)) return {false, levels_[top], false, -1};
  return {true, levels_[top], terminal_[top] != 0, int(top)};
}

}  // namespace siglab::sig
