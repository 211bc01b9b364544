// A synthetic sparse-reward task for SSG's reward model, shared by the RIM test and
// siglab_rim_bench: next states uniform in [0,1]^2; collision (-100, terminal) in a strip
// [0.5 - w/2, 0.5 + w/2] x [0, 0.2], goal (0, terminal) in a disc around (0.85, 0.5), each `share`
// of the area (0.02: w = 0.1, radius 0.08); every other step -1. Navigation's levels.
#pragma once

#include "reward_filter.hpp"
#include "ssg.hpp"

#include <siglab/abi/batch.h>

#include <cmath>
#include <vector>

namespace siglab::test {

inline const std::vector<float> kSparseLevels{-100.0f, -1.0f, 0.0f};
inline const std::vector<uint8_t> kSparseTerminal{1, 0, 1};

struct SparseData {
  std::vector<float> obs, act, reward, next;
  int n = 0;
};

inline float sparse_reward_at(float x, float y, float share) {
  const float w = 0.1f * share / 0.02f, radius = 0.08f * std::sqrt(share / 0.02f);
  if (x > 0.5f - w / 2 && x < 0.5f + w / 2 && y < 0.2f) return -100.0f;
  if (std::hypot(x - 0.85f, y - 0.5f) < radius) return 0.0f;
  return -1.0f;
}

inline SparseData make_sparse_data(int n, float share, uint64_t seed) {
  sdk::Rng rng(seed);
  SparseData d;
  d.n = n;
  for (int j = 0; j < n; ++j) {
    const float x = float(rng.uniform()), y = float(rng.uniform());
    d.next.insert(d.next.end(), {x, y});
    d.obs.insert(d.obs.end(), {x - 0.01f, y});
    d.act.insert(d.act.end(), {float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1))});
    d.reward.push_back(sparse_reward_at(x, y, share));
  }
  return d;
}

// RIM's record on held-out data after training SSG on `train`.
struct SparseRimResult {
  double recall[3] = {0, 0, 0}, precision[3] = {0, 0, 0};  // per level; precision NaN if never predicted
  double uncertain = 0;                                    // share of rows left unlabelled
  double l_r = 0;                                          // L_R on the held-out rows
};

inline SparseRimResult train_sparse_rim(sig::RimKind kind, sig::RimWeights weights, float threshold,
                                        const SparseData& train, const SparseData& held, int updates = 3000) {
  sig::SsgOptions o;
  o.hidden = {64, 64};
  o.rim = kind;
  o.rim_weights = weights;
  o.reward_levels = kSparseLevels;
  o.rim_lr = 1e-3f;
  sdk::Rng rng(9);
  sig::Ssg ssg(o, 2, 2, rng);
  const int batch = 256;
  for (int u = 0; u < updates; ++u) {
    const size_t first = size_t((u * batch) % (train.n - batch));
    siglab_batch b{};
    b.struct_size = sizeof b;
    b.n = batch;
    b.seq_len = 1;
    b.obs_dim = 2;
    b.act_dim = 2;
    b.obs = &train.obs[first * 2];
    b.act = &train.act[first * 2];
    b.reward = &train.reward[first];
    b.next_obs = &train.next[first * 2];
    ssg.update(b);
  }
  const sig::RewardFilter filter(kind, kSparseLevels, kSparseTerminal, threshold);
  std::vector<float> out(size_t(held.n) * ssg.reward_outputs());
  ssg.predict_reward(held.next.data(), held.n, out.data());
  double hit[3] = {0, 0, 0}, total[3] = {0, 0, 0}, predicted[3] = {0, 0, 0}, uncertain = 0;
  for (int j = 0; j < held.n; ++j) {
    const float r = held.reward[size_t(j)];
    const int truth = r == -100.0f ? 0 : (r == 0.0f ? 2 : 1);
    total[truth] += 1;
    const int level = filter.apply(&out[size_t(j) * ssg.reward_outputs()]).level;
    if (level >= 0) predicted[level] += 1;
    else uncertain += 1;
    hit[truth] += level == truth;
  }
  SparseRimResult res;
  for (int k = 0; k < 3; ++k) {
    res.recall[k] = total[k] > 0 ? hit[k] / total[k] : std::nan("");
    res.precision[k] = predicted[k] > 0 ? hit[k] / predicted[k] : std::nan("");
  }
  res.uncertain = uncertain / held.n;
  res.l_r = ssg.evaluate(held.obs.data(), held.act.data(), held.reward.data(), held.next.data(), held.n).l_r;
  return res;
}

}  // namespace siglab::test
