// siglab nn: weight initialisers. Draws come from siglab::sdk::Rng so a seed gives the same
// network on every platform. Entries are drawn in PyTorch's order (weight row by row, then bias).
#pragma once

#include <siglab/nn/dense.hpp>

#include <siglab/base/random.hpp>

namespace siglab::nn {

// PyTorch's nn.Linear default: kaiming_uniform(a = sqrt(5)) reduces to U(-1/sqrt(fan_in),
// 1/sqrt(fan_in)) for the weight, and the bias uses the same bound.
void init_pytorch_default(const Dense& layer, float* params, sdk::Rng& rng);

// Xavier/Glorot uniform with gain 1: U(-a, a), a = sqrt(6 / (fan_in + fan_out)), bias 0 (the SAC
// reference actor's weights_init_).
void init_xavier_uniform(const Dense& layer, float* params, sdk::Rng& rng);

}  // namespace siglab::nn
