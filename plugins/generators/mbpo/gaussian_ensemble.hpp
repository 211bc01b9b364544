// MBPO's model: an ensemble of probabilistic MLPs, member m mapping a standardised (s, a) to the
// mean and log-variance of y = (s' - s, r). Log-variances are soft-bounded by learned bounds the
// members share (official bnn.py):
//   lv = max_lv - softplus(max_lv - raw);  lv = min_lv + softplus(lv - min_lv)
// and the objective every training step lowers is
//   sum_m mean_{rows,dims}[(mu - y)^2 exp(-lv) + lv]            (Gaussian NLL, up to constants)
//   + bound_penalty (sum max_lv - sum min_lv)
//   + sum_m sum_l wd_l / 2 ||W_{m,l}||^2                         (per-layer weight decay)
// Each member has its own Adam; the bounds have one more.
#pragma once

#include <siglab/base/bytes.hpp>
#include <siglab/nn/adam.hpp>
#include <siglab/nn/mlp.hpp>

#include <siglab/base/random.hpp>

#include <span>
#include <vector>

namespace siglab::mbpo {

struct EnsembleOptions {
  int in = 0;   // obs_dim + act_dim
  int out = 0;  // obs_dim + 1 (s' - s, then r)
  std::vector<int> hidden;
  int members = 1;
  std::vector<float> weight_decay;  // hidden.size() + 1 values
  float lr = 1e-3f;
  float bound_penalty = 0.01f;
  float max_logvar_init = 0.5f;   // official: 0.5 and -10
  float min_logvar_init = -10.0f;
};

class GaussianEnsemble {
 public:
  GaussianEnsemble(const EnsembleOptions& options, sdk::Rng& rng);

  int members() const { return int(nets_.size()); }
  int in() const { return options_.in; }
  int out() const { return options_.out; }
  const EnsembleOptions& options() const { return options_; }

  // Member m on x (in x n, standardised): mean and soft-bounded log-variance, each (out x n).
  void predict(int m, nn::ConstMatMap x, nn::MatMap mean, nn::MatMap logvar);

  // The objective above over every member's own batch (xs[m]: in x B_m, ys[m]: out x B_m), with
  // its gradient left in grads() and bound_grads(). Returns the objective; *nll gets the mean
  // over members of their NLL term alone.
  double objective(std::span<const nn::ConstMatMap> xs, std::span<const nn::ConstMatMap> ys, double* nll = nullptr);
  // objective(), then one Adam step of every member and of the bounds.
  double train_step(std::span<const nn::ConstMatMap> xs, std::span<const nn::ConstMatMap> ys, double* nll = nullptr);
  // Mean squared error of member m's mean on (x, y), over rows and dims (official holdout score).
  double mse(int m, nn::ConstMatMap x, nn::ConstMatMap y);

  nn::Mlp& net(int m) { return nets_[size_t(m)]; }
  const nn::Mlp& net(int m) const { return nets_[size_t(m)]; }
  // [max_lv (out), min_lv (out)] and their gradient.
  std::span<float> bounds() { return bounds_; }
  std::span<const float> bound_grads() const { return bound_grads_; }

  void save(nn::ByteWriter& w) const;
  void load(nn::ByteReader& r);

 private:
  // One member's NLL on (x, y): adds its gradient into the member's grads and the bounds'.
  double member_nll(int m, nn::ConstMatMap x, nn::ConstMatMap y, double scale);

  EnsembleOptions options_;
  std::vector<nn::Mlp> nets_;
  std::vector<nn::Adam> adams_;
  std::vector<float> bounds_, bound_grads_;
  nn::Adam bound_adam_;
  nn::MlpWorkspace ws_;
  nn::Tensor dy_;
};

}  // namespace siglab::mbpo
