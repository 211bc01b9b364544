// siglab nn: the SAC policy head. The actor network outputs (2A x n): rows 0..A-1 the mean m,
// rows A..2A-1 log_std. With standard normal noise eps (reparameterisation):
//   ls = clamp(log_std, -20, 2), s = exp(ls), u = m + s eps, a = tanh(u)
//   log pi(a) = sum_i [ -eps_i^2/2 - ls_i - log(2 pi)/2 - log(1 - a_i^2 + 1e-6) ]
// The 1e-6 keeps the log finite when tanh saturates (as the reference SAC code does), so the value
// is the exact log-density of a only up to that term.
#pragma once

#include <siglab/nn/matrix.hpp>

#include <siglab/base/random.hpp>

namespace siglab::nn {

class TanhGaussian {
 public:
  static constexpr float kLogStdMin = -20.0f;
  static constexpr float kLogStdMax = 2.0f;
  static constexpr float kTanhEps = 1e-6f;

  // Draws eps (A x n) from rng in column order (sample by sample), then samples.
  void sample(ConstMatMap head, sdk::Rng& rng);
  // Samples with the given noise (A x n): tests and reproducible evaluations.
  void sample_with(ConstMatMap head, ConstMatMap eps);

  // Results of the last sample: actions (A x n) and log-probabilities (1 x n).
  ConstMatMap action() const { return a_.map(); }
  ConstMatMap log_prob() const { return logp_.map(); }
  ConstMatMap noise() const { return eps_.map(); }

  // Given dL/da (A x n) and dL/dlog_pi (1 x n) for the last sample, writes dL/dhead (2A x n).
  // Gradients through the clamp are 0 outside [-20, 2], as torch.clamp gives.
  void backward(ConstMatMap d_action, ConstMatMap d_logp, MatMap d_head) const;

  // The evaluation action tanh(mean) into act (A x n).
  static void deterministic(ConstMatMap head, MatMap act);

 private:
  void compute(ConstMatMap head);

  Tensor eps_;      // (A x n) noise
  Tensor ls_;       // (A x n) raw log_std, kept to mask the clamp's gradient
  Tensor std_;      // (A x n) exp(clamped log_std)
  Tensor a_;        // (A x n) tanh(u)
  Tensor logp_;     // (1 x n)
};

}  // namespace siglab::nn
