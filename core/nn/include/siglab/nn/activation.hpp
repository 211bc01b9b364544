// siglab nn: element-wise activations and their derivatives, expressed through the activation's
// own output so backward needs no pre-activation copy (ReLU: y > 0; tanh: 1 - y^2). SiLU
// (x sigmoid(x), MBPO's "swish") is the exception: its derivative is not a function of its output,
// so Mlp keeps a SiLU layer's pre-activation and uses times_silu_derivative.
#pragma once

#include <siglab/nn/matrix.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace siglab::nn {

enum class Activation { identity, relu, tanh, silu };

// Whether backward needs the layer's pre-activation, not only its output.
inline bool needs_pre_activation(Activation a) { return a == Activation::silu; }

inline Activation activation_from_string(const std::string& s) {
  if (s == "identity") return Activation::identity;
  if (s == "relu") return Activation::relu;
  if (s == "tanh") return Activation::tanh;
  if (s == "silu") return Activation::silu;
  throw std::invalid_argument("unknown activation: " + s);
}

// y <- y sigmoid(y), written as y / (1 + exp(-y)).
inline void silu_in_place(MatMap y) { y.array() /= (1.0f + (-y.array()).exp()); }

// y <- act(y + b), one pass over y (bias broadcast along the batch).
inline void add_bias_activate(MatMap y, const Eigen::Map<const Eigen::VectorXf>& b, Activation a) {
  switch (a) {
    case Activation::identity: y.colwise() += b; break;
    case Activation::relu: y = (y.colwise() + b).cwiseMax(0.0f); break;
    case Activation::tanh: y = (y.colwise() + b).array().tanh().matrix(); break;
    case Activation::silu: y.colwise() += b; silu_in_place(y); break;
  }
}

// g <- g * act'(.) where y is the activation's output.
inline void times_derivative(MatMap g, ConstMatMap y, Activation a) {
  switch (a) {
    case Activation::identity: break;
    case Activation::relu: g = (y.array() > 0.0f).select(g.array(), 0.0f).matrix(); break;
    case Activation::tanh: g.array() *= (1.0f - y.array().square()); break;
    case Activation::silu: throw std::logic_error("SiLU's derivative needs the pre-activation: times_silu_derivative");
  }
}

// g <- g * silu'(x) for the pre-activation x: sigmoid(x) (1 + x (1 - sigmoid(x))).
inline void times_silu_derivative(MatMap g, ConstMatMap x) {
  for (Eigen::Index j = 0; j < g.cols(); ++j)
    for (Eigen::Index i = 0; i < g.rows(); ++i) {
      const float s = 1.0f / (1.0f + std::exp(-x(i, j)));  // one exp per entry, not two
      g(i, j) *= s * (1.0f + x(i, j) * (1.0f - s));
    }
}

}  // namespace siglab::nn
