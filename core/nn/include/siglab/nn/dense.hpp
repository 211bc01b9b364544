// siglab nn: one fully connected layer, y = act(W x + b), over a batch of columns.
//
// The layer owns no memory: W and b live in the flat parameter vector of the network that holds
// the layer (so Adam, soft updates, clipping and save/load see one contiguous buffer), and the
// gradients at the same offsets in its flat gradient vector.
#pragma once

#include <siglab/nn/activation.hpp>
#include <siglab/nn/matrix.hpp>

#include <cstddef>

namespace siglab::nn {

enum class GradMode { none, overwrite, accumulate };

struct Dense {
  int in = 0;            // input features
  int out = 0;           // output features
  int ld = 0;            // leading dimension of W in the flat buffer (padded_ld(out))
  std::size_t w_off = 0; // offset of W (out x in, column-major, stride ld)
  std::size_t b_off = 0; // offset of b (out)
  Activation act = Activation::identity;

  Dense() = default;
  Dense(int in_features, int out_features, Activation a, std::size_t offset);

  // Floats this layer takes in the flat buffer: W with its padding rows, then b, each starting on a
  // 16-float boundary so every layer's W column is cache-line aligned.
  std::size_t size() const;

  MatMap weight(float* flat) const { return map_of(flat + w_off, out, in, ld); }
  ConstMatMap weight(const float* flat) const { return map_of(flat + w_off, out, in, ld); }
  Eigen::Map<Eigen::VectorXf> bias(float* flat) const { return {flat + b_off, out}; }
  Eigen::Map<const Eigen::VectorXf> bias(const float* flat) const { return {flat + b_off, out}; }

  // y (out x n) = act(W x + b); x is (in x n).
  void forward(const float* params, ConstMatMap x, MatMap y) const;
  // y (out x n) = W x + b, the pre-activation.
  void affine(const float* params, ConstMatMap x, MatMap y) const;
  // g (out x n) is dL/d(pre-activation) (the caller already applied act'). Writes or adds dW, db
  // into grads per `mode`, and dx = W^T g when dx is given. With relu_gate (the previous layer's
  // ReLU output, dx's shape), dx is also multiplied by that ReLU's derivative, as
  // times_derivative would, inside the product where the kernel takes it.
  void backward(const float* params, ConstMatMap x, ConstMatMap g, float* grads, GradMode mode, MatMap* dx,
                const ConstMatMap* relu_gate = nullptr) const;
};

}  // namespace siglab::nn
