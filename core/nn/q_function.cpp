#include <siglab/nn/q_function.hpp>

#include <algorithm>
#include <stdexcept>

namespace siglab::nn {

QFunction::QFunction(int obs_dim, int act_dim, std::vector<int> hidden)
    : obs_dim_(obs_dim), act_dim_(act_dim),
      net_(MlpSpec{obs_dim + act_dim, std::move(hidden), 1, Activation::relu, Activation::identity}) {}

void QFunction::concatenate(ConstMatMap obs, ConstMatMap act, Tensor& input) const {
  if (obs.rows() != obs_dim_ || act.rows() != act_dim_ || obs.cols() != act.cols())
    throw std::invalid_argument("QFunction: obs/act shapes (rows must be obs_dim and act_dim, columns equal)");
  const int od = obs_dim_, ad = act_dim_, n = static_cast<int>(obs.cols());
  input.resize(od + ad, n);
  // Column by column: with a few rows each, Eigen's block assignment copies them one float at a time.
  for (int j = 0; j < n; ++j) {
    float* column = input.data() + std::size_t(j) * input.ld();
    std::copy_n(obs.data() + std::size_t(j) * obs.outerStride(), od, column);
    std::copy_n(act.data() + std::size_t(j) * act.outerStride(), ad, column + od);
  }
}

ConstMatMap QFunction::forward(QWorkspace& ws, ConstMatMap obs, ConstMatMap act) const {
  concatenate(obs, act, ws.input);
  return net_.forward(ws.mlp, ws.input.cmap());
}

ConstMatMap QFunction::forward_input(QWorkspace& ws, ConstMatMap input) const {
  if (input.rows() != obs_dim_ + act_dim_) throw std::invalid_argument("QFunction::forward_input: input shape");
  return net_.forward(ws.mlp, input);
}

void QFunction::backward_params(QWorkspace& ws, ConstMatMap dq, GradMode mode) {
  net_.backward(ws.mlp, dq, mode, nullptr);
}

ConstMatMap QFunction::backward_action(QWorkspace& ws, ConstMatMap dq) {
  ws.d_input.resize(obs_dim_ + act_dim_, ws.mlp.n);
  MatMap dx = ws.d_input.map();
  net_.backward(ws.mlp, dq, GradMode::none, &dx);
  // The action rows of the input gradient, as a strided view of d_input.
  return map_of(static_cast<const float*>(ws.d_input.data()) + obs_dim_, act_dim_, ws.mlp.n, ws.d_input.ld());
}

}  // namespace siglab::nn
