// The held-out slice of real transitions that SSG never trains on, and RIM's per-level record on
// it. A transition is held out by a hash of its contents (s, a, r, s'), not by where it sits in the
// buffer, so the same transition is held out every time a batch draws it and the split needs
// nothing from the host. Each training batch is split into the rows SSG trains on and the held-out
// rows, on which RIM's filtered prediction is compared with the true level.
#pragma once

#include "reward_filter.hpp"
#include "ssg.hpp"

#include <siglab/abi/batch.h>

#include <cstdint>
#include <string>
#include <vector>

namespace siglab::sig {

// One timestep's held-out counts per level (index into the task's reward levels).
struct LevelCounts {
  std::vector<int64_t> truth;      // held-out rows whose real reward is that level
  std::vector<int64_t> predicted;  // held-out rows the filter labelled with that level
  std::vector<int64_t> correct;    // both
  int64_t uncertain = 0;           // held-out rows the filter left unlabelled
};

class Holdout {
 public:
  Holdout() = default;
  Holdout(float share, int obs_dim, int act_dim) : share_(share), obs_dim_(obs_dim), act_dim_(act_dim) {}

  // Whether this transition is in the held-out slice.
  bool held_out(const float* obs, const float* act, float reward, const float* next_obs) const;
  // Copies the rows SSG may train on into a batch view (valid until the next split) and keeps the
  // held-out rows for evaluate().
  siglab_batch split(const siglab_batch& b);
  // RIM's filtered predictions on the held-out rows of the last split, against their levels
  // (valid until the next call).
  const LevelCounts& evaluate(Ssg& ssg, const RewardFilter& filter);

 private:
  struct Rows {
    std::vector<float> obs, act, reward, next_obs;
    void clear();
    void add(const siglab_batch& b, uint32_t j, int obs_dim, int act_dim);
    uint32_t n() const { return uint32_t(reward.size()); }
  };
  float share_ = 0.0f;
  int obs_dim_ = 0, act_dim_ = 0;
  Rows train_, held_;
  std::vector<float> rim_out_;
  LevelCounts counts_;
};

// Scalar keys per reward level, made once ("sig/level1/recall" style; no string built per step).
struct LevelKeys {
  std::vector<std::string> imagined, truth, predicted, correct;
  explicit LevelKeys(size_t levels = 0);
};

}  // namespace siglab::sig
