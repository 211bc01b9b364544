#include "holdout.hpp"

#include <cstring>

namespace siglab::sig {

namespace {
// FNV-1a over raw bytes: stable across runs and machines with the same float layout.
uint64_t fnv1a(const void* data, size_t bytes, uint64_t h) {
  const auto* p = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}
}  // namespace

bool Holdout::held_out(const float* obs, const float* act, float reward, const float* next_obs) const {
  if (share_ <= 0.0f) return false;
  uint64_t h = 0xcbf29ce484222325ull;
  h = fnv1a(obs, sizeof(float) * size_t(obs_dim_), h);
  h = fnv1a(act, sizeof(float) * size_t(act_dim_), h);
  h = fnv1a(&reward, sizeof reward, h);
  h = fnv1a(next_obs, sizeof(float) * size_t(obs_dim_), h);
  // The top 24 bits as a uniform number in [0, 1).
  return double(h >> 40) / double(1u << 24) < double(share_);
}

void Holdout::Rows::clear() {
  obs.clear();
  act.clear();
  reward.clear();
  next_obs.clear();
}

void Holdout::Rows::add(const siglab_batch& b, uint32_t j, int obs_dim, int act_dim) {
  obs.insert(obs.end(), b.obs + size_t(j) * obs_dim, b.obs + size_t(j + 1) * obs_dim);
  act.insert(act.end(), b.act + size_t(j) * act_dim, b.act + size_t(j + 1) * act_dim);
  reward.push_back(b.reward[j]);
  next_obs.insert(next_obs.end(), b.next_obs + size_t(j) * obs_dim, b.next_obs + size_t(j + 1) * obs_dim);
}

siglab_batch Holdout::split(const siglab_batch& b) {
  train_.clear();
  held_.clear();
  for (uint32_t j = 0; j < b.n; ++j) {
    const bool held = held_out(b.obs + size_t(j) * obs_dim_, b.act + size_t(j) * act_dim_, b.reward[j],
                               b.next_obs + size_t(j) * obs_dim_);
    (held ? held_ : train_).add(b, j, obs_dim_, act_dim_);
  }
  siglab_batch t = b;
  t.n = train_.n();
  t.obs = train_.obs.data();
  t.act = train_.act.data();
  t.reward = train_.reward.data();
  t.next_obs = train_.next_obs.data();
  // Per-row flags of the original batch no longer line up with the copied rows.
  t.mask = t.mc_return = nullptr;
  t.is_demo = t.is_imagined = t.valid = nullptr;
  return t;
}

const LevelCounts& Holdout::evaluate(Ssg& ssg, const RewardFilter& filter) {
  const size_t k = filter.level_count();
  LevelCounts& c = counts_;
  c.truth.assign(k, 0);
  c.predicted.assign(k, 0);
  c.correct.assign(k, 0);
  c.uncertain = 0;
  const uint32_t n = held_.n();
  if (n == 0 || k == 0) return c;
  const int outs = ssg.reward_outputs();
  rim_out_.resize(size_t(n) * outs);
  ssg.predict_reward(held_.next_obs.data(), int(n), rim_out_.data());
  for (uint32_t j = 0; j < n; ++j) {
    const int truth = ssg.reward_model().label_of(held_.reward[j]);
    const FilteredReward r = filter.apply(&rim_out_[size_t(j) * outs]);
    if (truth >= 0) ++c.truth[size_t(truth)];
    if (r.level >= 0) ++c.predicted[size_t(r.level)];
    else ++c.uncertain;
    if (truth >= 0 && r.level == truth) ++c.correct[size_t(truth)];
  }
  return c;
}

LevelKeys::LevelKeys(size_t levels) {
  for (size_t i = 0; i < levels; ++i) {
    const std::string base = "sig/level" + std::to_string(i) + "/";
    imagined.push_back(base + "imagined");
    truth.push_back(base + "heldout");
    predicted.push_back(base + "predicted");
    correct.push_back(base + "correct");
  }
}

}  // namespace siglab::sig
