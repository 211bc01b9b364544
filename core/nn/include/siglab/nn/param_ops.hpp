// siglab nn: operations on whole flat parameter/gradient vectors.
#pragma once

#include <initializer_list>
#include <span>

namespace siglab::nn {

// Polyak averaging of a target network: target <- (1 - tau) target + tau source.
void soft_update(std::span<float> target, std::span<const float> source, float tau);

// Copies source into target (hard update, used once when targets are created).
void copy_params(std::span<float> target, std::span<const float> source);

// Euclidean norm over several gradient vectors together (e.g. both critics).
double grad_norm(std::initializer_list<std::span<const float>> grads);

// Scales all grads by max_norm / (norm + 1e-6) when their joint norm exceeds max_norm, like
// torch.nn.utils.clip_grad_norm_. Returns the norm before clipping.
double clip_grad_norm(std::initializer_list<std::span<float>> grads, double max_norm);

// True when every value is finite.
bool all_finite(std::span<const float> values);

}  // namespace siglab::nn
