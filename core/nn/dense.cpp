#include <siglab/nn/dense.hpp>

#include <siglab/nn/blocking.hpp>
#include <siglab/nn/gemm.hpp>

namespace siglab::nn {

namespace {
std::size_t round16(std::size_t n) { return (n + 15) / 16 * 16; }
}  // namespace

Dense::Dense(int in_features, int out_features, Activation a, std::size_t offset)
    : in(in_features), out(out_features), ld(padded_ld(out_features)), act(a) {
  w_off = offset;
  b_off = offset + round16(static_cast<std::size_t>(ld) * static_cast<std::size_t>(in));
  pin_eigen_blocking();  // before the first product any network of this library runs
}

std::size_t Dense::size() const {
  return round16(static_cast<std::size_t>(ld) * static_cast<std::size_t>(in)) +
         round16(static_cast<std::size_t>(out));
}

void Dense::forward(const float* params, ConstMatMap x, MatMap y) const {
  // Bias and ReLU in the kernel's epilogue where it takes the shape; tanh and SiLU after it.
  const bool fusable = act == Activation::identity || act == Activation::relu;
  const Epilogue epilogue{fusable ? bias(params).data() : nullptr, act == Activation::relu};
  const bool by_kernel = gemm_nn(weight(params), x, y, false, epilogue);
  if (!by_kernel) y.noalias() = weight(params) * x;
  if (!(by_kernel && fusable)) add_bias_activate(y, bias(params), act);
}

void Dense::affine(const float* params, ConstMatMap x, MatMap y) const {
  if (gemm_nn(weight(params), x, y, false, Epilogue{bias(params).data(), false})) return;
  y.noalias() = weight(params) * x;
  y.colwise() += bias(params);
}

void Dense::backward(const float* params, ConstMatMap x, ConstMatMap g, float* grads, GradMode mode, MatMap* dx,
                     const ConstMatMap* relu_gate) const {
  if (mode == GradMode::overwrite) {
    if (!gemm_nt(g, x, weight(grads), false)) weight(grads).noalias() = g * x.transpose();
    bias(grads) = g.rowwise().sum();
  } else if (mode == GradMode::accumulate) {
    if (!gemm_nt(g, x, weight(grads), true)) weight(grads).noalias() += g * x.transpose();
    bias(grads) += g.rowwise().sum();
  }
  if (!dx) return;
  const Epilogue gate = relu_gate ? Epilogue{nullptr, false, relu_gate->data(), relu_gate->outerStride()} : Epilogue{};
  if (gemm_tn(weight(params), g, *dx, gate)) return;
  dx->noalias() = weight(params).transpose() * g;
  if (relu_gate) times_derivative(*dx, *relu_gate, Activation::relu);
}

}  // namespace siglab::nn
