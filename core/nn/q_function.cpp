#include <siglab/nn/q_function.hpp>

#include <stdexcept>

namespace siglab::nn {

QFunction::QFunction(int obs_dim, int act_dim, std::vector<int> hidden)
    : obs_dim_(obs_dim), act_dim_(act_dim),
      net_(MlpSpec{obs_dim + act_dim, std::move(hidden), 1, Activation::relu, Activation::identity}) {}

ConstMatMap QFunction::forward(QWorkspace& ws, ConstMatMap obs, ConstMatMap act) const {
  if (obs.rows() != obs_dim_ || act.rows() != act_dim_ || obs.cols() != act.cols())
    throw std::invalid_argument("QFunction::forward: obs/act shapes");
  const int n = static_cast<int>(obs.cols());
  ws.input.resize(obs_dim_ + act_dim_, n);
  MatMap in = ws.input.map();
  in.topRows(obs_dim_) = obs;
  in.bottomRows(act_dim_) = act;
  return net_.forward(ws.mlp, ws.input.cmap());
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
