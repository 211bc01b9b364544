// siglab rl: the critic target every algorithm shares, so MCAC is one option rather than five
// copies (spec: algorithms.md, "MCAC").
//
//   y_i = r_i + gamma * mask_i * v_i             v_i: the algorithm's bootstrap value of s'_i
//   MCAC: y_i = max(y_i, G_i) where G_i is finite (imagined transitions carry NaN and keep y_i)
//
// Header-only and allocation-free: spans in, span out, one pass.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>

namespace siglab::rl {

struct TargetOptions {
  float gamma = 0.99f;  // discount
  bool mcac = false;    // lower-bound the target by the Monte Carlo return where it is known
};

// MCAC's lower bound alone: y_i <- max(y_i, G_i) for every finite G_i.
inline void apply_mc_lower_bound(std::span<float> y, std::span<const float> mc_return) {
  if (mc_return.size() != y.size()) throw std::invalid_argument("apply_mc_lower_bound: sizes differ");
  for (std::size_t i = 0; i < y.size(); ++i) {
    const float g = mc_return[i];
    if (std::isfinite(g) && g > y[i]) y[i] = g;
  }
}

// The one-step target. mc_return may be empty unless options.mcac is set.
inline void critic_target(std::span<const float> reward, std::span<const float> mask,
                          std::span<const float> next_value, std::span<const float> mc_return,
                          const TargetOptions& options, std::span<float> y) {
  const std::size_t n = y.size();
  if (reward.size() != n || mask.size() != n || next_value.size() != n)
    throw std::invalid_argument("critic_target: reward, mask, next_value and y differ in length");
  for (std::size_t i = 0; i < n; ++i) y[i] = reward[i] + options.gamma * mask[i] * next_value[i];
  if (options.mcac) {
    if (mc_return.size() != n) throw std::invalid_argument("critic_target: MCAC needs one mc_return per sample");
    apply_mc_lower_bound(y, mc_return);
  }
}

}  // namespace siglab::rl
