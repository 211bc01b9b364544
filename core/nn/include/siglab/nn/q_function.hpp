// siglab nn: a critic Q(s, a): an Mlp over the concatenated input [obs; act] with one output.
// The concatenation copy costs (obs_dim + act_dim) floats per sample, negligible next to the
// hidden layers, and keeps the first layer one GEMM.
#pragma once

#include <siglab/nn/mlp.hpp>

namespace siglab::nn {

// Scratch of one use of a QFunction (training batch, target batch, ...).
struct QWorkspace {
  Tensor input;       // ((obs_dim + act_dim) x n) the concatenated input
  Tensor d_input;     // ((obs_dim + act_dim) x n) dQ/d(input), when asked
  MlpWorkspace mlp;
};

class QFunction {
 public:
  QFunction() = default;
  QFunction(int obs_dim, int act_dim, std::vector<int> hidden);

  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }
  Mlp& net() { return net_; }
  const Mlp& net() const { return net_; }

  // q (1 x n) for obs (obs_dim x n) and act (act_dim x n).
  ConstMatMap forward(QWorkspace& ws, ConstMatMap obs, ConstMatMap act) const;
  // The same from an input already concatenated (concatenate()): two critics fed one batch share
  // one copy. `input` must stay unchanged until ws's backward.
  ConstMatMap forward_input(QWorkspace& ws, ConstMatMap input) const;
  // input <- [obs; act] ((obs_dim + act_dim) x n).
  void concatenate(ConstMatMap obs, ConstMatMap act, Tensor& input) const;
  // Parameter gradients of L given dq = dL/dq (1 x n) of ws's last forward.
  void backward_params(QWorkspace& ws, ConstMatMap dq, GradMode mode);
  // dL/d(act) (act_dim x n) only: no parameter gradients (the actor step must not touch them).
  ConstMatMap backward_action(QWorkspace& ws, ConstMatMap dq);

 private:
  int obs_dim_ = 0, act_dim_ = 0;
  Mlp net_;
};

}  // namespace siglab::nn
