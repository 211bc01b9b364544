#include <siglab/nn/param_ops.hpp>

#include <Eigen/Core>

#include <cmath>
#include <stdexcept>

namespace siglab::nn {

namespace {
Eigen::Map<Eigen::ArrayXf> arr(std::span<float> s) { return {s.data(), static_cast<Eigen::Index>(s.size())}; }
Eigen::Map<const Eigen::ArrayXf> arr(std::span<const float> s) {
  return {s.data(), static_cast<Eigen::Index>(s.size())};
}
}  // namespace

void soft_update(std::span<float> target, std::span<const float> source, float tau) {
  if (target.size() != source.size()) throw std::invalid_argument("soft_update: sizes differ");
  arr(target) = (1.0f - tau) * arr(target) + tau * arr(source);
}

void copy_params(std::span<float> target, std::span<const float> source) {
  if (target.size() != source.size()) throw std::invalid_argument("copy_params: sizes differ");
  arr(target) = arr(source);
}

double grad_norm(std::initializer_list<std::span<const float>> grads) {
  double sum = 0.0;
  for (const auto& g : grads) sum += static_cast<double>(arr(g).matrix().squaredNorm());
  return std::sqrt(sum);
}

double clip_grad_norm(std::initializer_list<std::span<float>> grads, double max_norm) {
  double sum = 0.0;
  for (const auto& g : grads) sum += static_cast<double>(arr(g).matrix().squaredNorm());
  const double norm = std::sqrt(sum);
  const double coef = max_norm / (norm + 1e-6);
  if (coef < 1.0)
    for (const auto& g : grads) arr(g) *= static_cast<float>(coef);
  return norm;
}

bool all_finite(std::span<const float> values) { return arr(values).isFinite().all(); }

}  // namespace siglab::nn
