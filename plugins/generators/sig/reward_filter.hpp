// The reward filter of eq. 8, generalised to the task's reward levels, for either form of RIM:
//   l1      a prediction within eps0 of a level becomes that level (the nearest, should two
//           overlap); otherwise it is uncertain.
//   levels  the most probable level, if its probability is at least `confidence`; otherwise
//           uncertain.
// An uncertain step's imagined round yields no sample (or is cut there: option `uncertain`). A
// terminal level (success, collision) ends the imagined trajectory with mask 0. Tasks without
// levels (continuous reward, Pendulum) pass the l1 prediction through.
#pragma once

#include "reward_model.hpp"

#include <cstdint>
#include <vector>

namespace siglab::sig {

struct FilteredReward {
  bool certain = true;    // false: no level within eps0 / no level confident enough
  float reward = 0.0f;    // the level (or the raw prediction for a continuous task)
  bool terminal = false;  // the level ends the episode
  int level = -1;         // index of the level in the task's list; -1 if uncertain or continuous
};

class RewardFilter {
 public:
  RewardFilter() = default;
  // l1: eps0 is the half-width of eq. 8. levels: `threshold` is the confidence a level needs.
  RewardFilter(RimKind kind, std::vector<float> levels, std::vector<uint8_t> terminal, float threshold);
  // The paper's filter (l1).
  RewardFilter(std::vector<float> levels, std::vector<uint8_t> terminal, float eps0)
      : RewardFilter(RimKind::l1, std::move(levels), std::move(terminal), eps0) {}

  bool continuous() const { return levels_.empty(); }
  size_t level_count() const { return levels_.size(); }
  // rim_output: what RewardModel::predict wrote for one sample (1 value, or level_count()).
  FilteredReward apply(const float* rim_output) const;
  FilteredReward apply(float predicted) const { return apply(&predicted); }

 private:
  FilteredReward snap(float predicted) const;
  FilteredReward most_probable(const float* probs) const;

  RimKind kind_ = RimKind::l1;
  std::vector<float> levels_;
  std::vector<uint8_t> terminal_;
  float threshold_ = 0.01f;
};

}  // namespace siglab::sig
