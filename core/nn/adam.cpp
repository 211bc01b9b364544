#include <siglab/nn/adam.hpp>

#include <cmath>
#include <stdexcept>

namespace siglab::nn {

void Adam::step(std::span<float> params, std::span<const float> grads) {
  if (params.size() != m_.size() || grads.size() != m_.size())
    throw std::invalid_argument("Adam::step: size differs from the optimiser's");
  ++t_;
  const AdamOptions& o = options_;
  // Bias corrections in double: b2^t stays accurate over millions of steps.
  const double bc1 = 1.0 - std::pow(static_cast<double>(o.beta1), static_cast<double>(t_));
  const double bc2 = 1.0 - std::pow(static_cast<double>(o.beta2), static_cast<double>(t_));
  const float step_size = static_cast<float>(o.lr / bc1);
  const float inv_bc2_sqrt = static_cast<float>(1.0 / std::sqrt(bc2));
  // One pass over the four arrays, where three Eigen assignments read g, m and v twice: the same
  // arithmetic per element, in the same order. It vectorises because this file is compiled with
  // -fno-math-errno (std::sqrt then needs no errno path; its result is the same).
  const float b1 = o.beta1, b2 = o.beta2, c1 = 1.0f - o.beta1, c2 = 1.0f - o.beta2, eps = o.eps;
  float* __restrict p = params.data();
  float* __restrict m = m_.data();
  float* __restrict v = v_.data();
  const float* __restrict g = grads.data();
  const std::size_t n = m_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const float mi = b1 * m[i] + c1 * g[i];
    const float vi = b2 * v[i] + c2 * (g[i] * g[i]);
    m[i] = mi;
    v[i] = vi;
    p[i] -= step_size * mi / (std::sqrt(vi) * inv_bc2_sqrt + eps);
  }
}

}  // namespace siglab::nn
