#include "imagination.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace siglab::sig {

namespace {
bool finite(const float* x, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}
}  // namespace

void Imaginer::set_bounds(std::vector<float> low, std::vector<float> high, BoundsPolicy policy) {
  const bool valid = low.size() == size_t(obs_dim_) && high.size() == size_t(obs_dim_);
  low_ = valid ? std::move(low) : std::vector<float>{};
  high_ = valid ? std::move(high) : std::vector<float>{};
  bounds_ = valid ? policy : BoundsPolicy::off;
}

bool Imaginer::keep_in_bounds(float* s, ImagineCounts& c) const {
  if (bounds_ == BoundsPolicy::off) return true;
  bool outside = false;
  for (int i = 0; i < obs_dim_; ++i) outside = outside || s[i] < low_[size_t(i)] || s[i] > high_[size_t(i)];
  if (!outside) return true;
  if (bounds_ == BoundsPolicy::cut) return false;
  for (int i = 0; i < obs_dim_; ++i) s[i] = std::clamp(s[i], low_[size_t(i)], high_[size_t(i)]);
  ++c.clipped_steps;
  return true;
}

void Imaginer::reserve(uint32_t b, uint32_t horizon) {
  const size_t rows = size_t(b) * horizon;
  // resize never shrinks capacity: the steady state allocates nothing.
  obs_.resize(rows * obs_dim_);
  act_.resize(rows * act_dim_);
  reward_.resize(rows);
  level_.resize(rows);
  next_obs_.resize(rows * obs_dim_);
  mask_.resize(rows);
  trajectory_.reserve(horizon);
  length_.assign(b, 0);
  dropped_.assign(b, 0);
  cur_.resize(size_t(b) * obs_dim_);
  step_obs_.resize(size_t(b) * obs_dim_);
  step_act_.resize(size_t(b) * act_dim_);
  step_next_.resize(size_t(b) * obs_dim_);
  in_bounds_.resize(b);
  active_.resize(b);
  still_.clear();
}

ImagineCounts Imaginer::run(Ssg& ssg, const RewardFilter& filter, const float* starts, uint32_t b, uint32_t horizon,
                            const sdk::Policy& policy, const sdk::TransitionSink& sink) {
  ImagineCounts c;
  level_steps_.assign(filter.level_count(), 0);
  if (b == 0 || horizon == 0) return c;
  reserve(b, horizon);
  std::copy_n(starts, size_t(b) * obs_dim_, cur_.begin());
  for (uint32_t i = 0; i < b; ++i) active_[i] = i;
  size_t m = b;

  for (uint32_t k = 0; k < horizon && m > 0; ++k) {
    // One batched step of the active trajectories: a ~ pi(s), s' = f(s, a) kept inside the
    // world's bounds, r = h(s').
    for (size_t p = 0; p < m; ++p)
      std::copy_n(&cur_[size_t(active_[p]) * obs_dim_], obs_dim_, &step_obs_[p * obs_dim_]);
    policy.act(step_obs_.data(), uint32_t(m), uint32_t(obs_dim_), false, step_act_.data(), uint32_t(act_dim_));
    ssg.predict_next(step_obs_.data(), step_act_.data(), int(m), step_next_.data());
    for (size_t p = 0; p < m; ++p) in_bounds_[p] = keep_in_bounds(&step_next_[p * obs_dim_], c);
    const int outs = ssg.reward_outputs();
    step_reward_.resize(m * size_t(outs));
    ssg.predict_reward(step_next_.data(), int(m), step_reward_.data());

    still_.clear();
    for (size_t p = 0; p < m; ++p) {
      const uint32_t i = active_[p];
      const float* a = &step_act_[p * act_dim_];
      const float* s2 = &step_next_[p * obs_dim_];
      if (!finite(a, act_dim_) || !finite(s2, obs_dim_)) {
        dropped_[i] = 1;
        ++c.rejected_nonfinite;
        continue;
      }
      if (!in_bounds_[p]) {
        // Cut at the bounds: keep the steps before, as the option truncate does for rewards.
        if (length_[i] == 0) {
          dropped_[i] = 1;
          ++c.rejected_out_of_bounds;
        } else {
          ++c.truncated_out_of_bounds;
        }
        continue;
      }
      const FilteredReward r = filter.apply(&step_reward_[p * size_t(outs)]);
      if (!r.certain) {
        // The paper skips the whole round; the option keeps the steps before this one.
        if (uncertain_ == UncertainPolicy::discard || length_[i] == 0) {
          dropped_[i] = 1;
          ++c.rejected_uncertain;
        } else {
          ++c.truncated_uncertain;
        }
        continue;
      }
      const size_t row = size_t(i) * horizon + k;
      std::copy_n(&step_obs_[p * obs_dim_], obs_dim_, &obs_[row * obs_dim_]);
      std::copy_n(a, act_dim_, &act_[row * act_dim_]);
      std::copy_n(s2, obs_dim_, &next_obs_[row * obs_dim_]);
      reward_[row] = r.reward;
      level_[row] = r.level;
      mask_[row] = r.terminal ? 0.0f : 1.0f;
      ++length_[i];
      if (r.terminal) {
        ++c.terminal;
        continue;
      }
      std::copy_n(s2, obs_dim_, &cur_[size_t(i) * obs_dim_]);
      still_.push_back(i);
    }
    std::copy(still_.begin(), still_.end(), active_.begin());
    m = still_.size();
  }

  for (uint32_t i = 0; i < b; ++i) {
    if (dropped_[i] || length_[i] == 0) continue;
    const size_t row = size_t(i) * horizon;
    const siglab_batch t = trajectory_.view(length_[i], &obs_[row * obs_dim_], &act_[row * act_dim_], &reward_[row],
                                            &next_obs_[row * obs_dim_], &mask_[row]);
    sink.append(t);
    ++c.trajectories;
    c.transitions += t.n;
    for (uint32_t k = 0; k < t.n; ++k)
      if (level_[row + k] >= 0) ++level_steps_[size_t(level_[row + k])];
  }
  return c;
}

}  // namespace siglab::sig
