#include <siglab/nn/init.hpp>

#include <cmath>

namespace siglab::nn {

namespace {
void fill_uniform(const Dense& layer, float* params, sdk::Rng& rng, double w_bound, double b_bound) {
  MatMap w = layer.weight(params);
  for (int i = 0; i < layer.out; ++i)
    for (int j = 0; j < layer.in; ++j) w(i, j) = static_cast<float>(rng.uniform(-w_bound, w_bound));
  auto b = layer.bias(params);
  for (int i = 0; i < layer.out; ++i)
    b(i) = b_bound > 0.0 ? static_cast<float>(rng.uniform(-b_bound, b_bound)) : 0.0f;
}
}  // namespace

void init_pytorch_default(const Dense& layer, float* params, sdk::Rng& rng) {
  const double bound = 1.0 / std::sqrt(static_cast<double>(layer.in));
  fill_uniform(layer, params, rng, bound, bound);
}

void init_xavier_uniform(const Dense& layer, float* params, sdk::Rng& rng) {
  const double bound = std::sqrt(6.0 / static_cast<double>(layer.in + layer.out));
  fill_uniform(layer, params, rng, bound, 0.0);
}

}  // namespace siglab::nn
