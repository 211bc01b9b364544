// siglab nn: element-wise activations and their derivatives, expressed through the activation's
// own output so backward needs no pre-activation copy (ReLU: y > 0; tanh: 1 - y^2).
#pragma once

#include <siglab/nn/matrix.hpp>

#include <stdexcept>
#include <string>

namespace siglab::nn {

enum class Activation { identity, relu, tanh };

inline Activation activation_from_string(const std::string& s) {
  if (s == "identity") return Activation::identity;
  if (s == "relu") return Activation::relu;
  if (s == "tanh") return Activation::tanh;
  throw std::invalid_argument("unknown activation: " + s);
}

// y <- act(y + b), one pass over y (bias broadcast along the batch).
inline void add_bias_activate(MatMap y, const Eigen::Map<const Eigen::VectorXf>& b, Activation a) {
  switch (a) {
    case Activation::identity: y.colwise() += b; break;
    case Activation::relu: y = (y.colwise() + b).cwiseMax(0.0f); break;
    case Activation::tanh: y = (y.colwise() + b).array().tanh().matrix(); break;
  }
}

// g <- g * act'(.) where y is the activation's output.
inline void times_derivative(MatMap g, ConstMatMap y, Activation a) {
  switch (a) {
    case Activation::identity: break;
    case Activation::relu: g = (y.array() > 0.0f).select(g.array(), 0.0f).matrix(); break;
    case Activation::tanh: g.array() *= (1.0f - y.array().square()); break;
  }
}

}  // namespace siglab::nn
