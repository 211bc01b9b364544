// siglab rl: the critic target every algorithm shares, so MCAC is one option rather than five
// copies (Wilcox et al. 2022, MCAC; docs/architecture.md).
//
//   y_i = r_i + gamma * mask_i * v_i             v_i: the algorithm's bootstrap value of s'_i
//   MCAC: y_i = max(y_i, G_i) where G_i is finite (imagined transitions carry NaN and keep y_i)
//
// GQE's lambda-return target over windows of seq_len consecutive steps of one trajectory:
//   G^(h) = sum_{k<h} gamma^k r_k + gamma^h mask_{h-1} v_{h-1}      (h-step return, h = 1..m)
//   y = sum_h w_h G^(h),   w_h = (1 - lambda) lambda^(h-1) / (1 - lambda^m)
// where m is the number of steps the window has: it ends at the first invalid step or right
// after a terminal (mask 0), and the weights are renormalised over those m steps. The weights
// are taken as lambda^(h-1) / sum_{h<=m} lambda^(h-1), the same numbers, which also hold for
// lambda = 1 (the plain mean) and lambda = 0 (the one-step target).
//
// Header-only and allocation-free: spans in, span out, one pass.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>

namespace siglab::rl {

struct TargetOptions {
  float gamma = 0.99f;  // discount
  bool mcac = false;    // lower-bound the target by the Monte Carlo return where it is known
};

// MCAC's bound on one target: max(y, G), or y where G is unknown (NaN: imagined, episode open).
inline float mc_lower_bound(float y, float mc_return) {
  return std::isfinite(mc_return) && mc_return > y ? mc_return : y;
}

// MCAC's lower bound alone: y_i <- max(y_i, G_i) for every finite G_i.
inline void apply_mc_lower_bound(std::span<float> y, std::span<const float> mc_return) {
  if (mc_return.size() != y.size()) throw std::invalid_argument("apply_mc_lower_bound: sizes differ");
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = mc_lower_bound(y[i], mc_return[i]);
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

struct LambdaOptions {
  float gamma = 0.99f;
  float lambda = 0.9f;
  bool mcac = false;  // lower-bound each window's target by its first step's Monte Carlo return
};

// Windows laid out [sample][step]: reward, mask, valid, next_value and mc_return hold
// y.size() * seq_len values; y gets one target per window. next_value: the bootstrap value of
// every step's next state (ignored where the step is invalid). mc_return may be empty unless
// options.mcac is set.
inline void lambda_return_target(std::span<const float> reward, std::span<const float> mask,
                                 std::span<const uint8_t> valid, std::span<const float> next_value,
                                 std::span<const float> mc_return, std::size_t seq_len,
                                 const LambdaOptions& options, std::span<float> y) {
  const std::size_t rows = y.size() * seq_len;
  if (seq_len == 0 || reward.size() != rows || mask.size() != rows || valid.size() != rows || next_value.size() != rows)
    throw std::invalid_argument("lambda_return_target: reward, mask, valid and next_value need y.size() * seq_len values");
  if (options.mcac && mc_return.size() != rows)
    throw std::invalid_argument("lambda_return_target: MCAC needs one mc_return per step");
  const double gamma = options.gamma, lambda = options.lambda;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const std::size_t base = i * seq_len;
    if (!valid[base]) throw std::invalid_argument("lambda_return_target: a window's first step must be valid");
    double rewards = 0.0, discount = 1.0, weight = 1.0, weighted = 0.0, weights = 0.0;
    for (std::size_t k = 0; k < seq_len && valid[base + k]; ++k) {
      rewards += discount * reward[base + k];
      discount *= gamma;
      const double g = rewards + discount * mask[base + k] * next_value[base + k];
      weighted += weight * g;
      weights += weight;
      weight *= lambda;
      if (mask[base + k] == 0.0f) break;  // a terminal ends the window
    }
    y[i] = static_cast<float>(weighted / weights);
    if (options.mcac) y[i] = mc_lower_bound(y[i], mc_return[base]);
  }
}

}  // namespace siglab::rl
