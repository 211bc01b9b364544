#include <siglab/nn/adam.hpp>

#include <Eigen/Core>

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
  const Eigen::Index n = static_cast<Eigen::Index>(m_.size());
  Eigen::Map<Eigen::ArrayXf> p(params.data(), n), m(m_.data(), n), v(v_.data(), n);
  Eigen::Map<const Eigen::ArrayXf> g(grads.data(), n);
  // One fused pass per array (Eigen evaluates each assignment as one vectorised loop).
  m = o.beta1 * m + (1.0f - o.beta1) * g;
  v = o.beta2 * v + (1.0f - o.beta2) * g.square();
  p -= step_size * m / (v.sqrt() * inv_bc2_sqrt + o.eps);
}

}  // namespace siglab::nn
