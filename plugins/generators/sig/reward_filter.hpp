// The reward filter of eq. 8, generalised to the task's reward levels: a RIM prediction within
// eps0 of a level becomes that level (the nearest, should two overlap); otherwise it is uncertain
// and the imagined round it belongs to yields no sample. A terminal level (success, collision)
// ends the imagined trajectory with mask 0. Tasks without levels (continuous reward, Pendulum)
// pass the prediction through.
#pragma once

#include <cstdint>
#include <vector>

namespace siglab::sig {

struct FilteredReward {
  bool certain = true;    // false: no level within eps0
  float reward = 0.0f;    // the level (or the raw prediction for a continuous task)
  bool terminal = false;  // the level ends the episode
};

class RewardFilter {
 public:
  RewardFilter() = default;
  RewardFilter(std::vector<float> levels, std::vector<uint8_t> terminal, float eps0);

  bool continuous() const { return levels_.empty(); }
  FilteredReward apply(float predicted) const;

 private:
  std::vector<float> levels_;
  std::vector<uint8_t> terminal_;
  float eps0_ = 0.01f;
};

}  // namespace siglab::sig
