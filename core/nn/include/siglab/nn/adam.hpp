// siglab nn: Adam (Kingma & Ba) with bias correction, in PyTorch's arithmetic order:
//   m <- b1 m + (1-b1) g ;  v <- b2 v + (1-b2) g^2
//   p <- p - (lr / (1 - b1^t)) * m / (sqrt(v) / sqrt(1 - b2^t) + eps)
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace siglab::nn {

struct AdamOptions {
  float lr = 3e-4f;
  float beta1 = 0.9f;
  float beta2 = 0.999f;
  float eps = 1e-8f;
};

class Adam {
 public:
  Adam() = default;
  Adam(std::size_t size, AdamOptions options) : options_(options), m_(size, 0.0f), v_(size, 0.0f) {}

  // One step over params with grads (both of the size given at construction).
  void step(std::span<float> params, std::span<const float> grads);

  const AdamOptions& options() const { return options_; }
  void set_lr(float lr) { options_.lr = lr; }
  int64_t steps() const { return t_; }

  // State for checkpoints: step count and both moments.
  int64_t& step_count() { return t_; }
  std::vector<float>& first_moment() { return m_; }
  std::vector<float>& second_moment() { return v_; }
  const std::vector<float>& first_moment() const { return m_; }
  const std::vector<float>& second_moment() const { return v_; }

 private:
  AdamOptions options_;
  std::vector<float> m_, v_;
  int64_t t_ = 0;
};

}  // namespace siglab::nn
