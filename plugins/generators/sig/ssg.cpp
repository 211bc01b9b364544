#include "ssg.hpp"

#include <siglab/nn/checkpoint.hpp>

#include <siglab/sdk/types.hpp>

#include <cmath>

namespace siglab::sig {

using nn::ConstMatMap;
using nn::MatMap;

namespace {

nn::Mlp make_net(int in, const std::vector<int>& hidden, int out, nn::Activation out_act, sdk::Rng& rng) {
  nn::Mlp net(nn::MlpSpec{in, hidden, out, nn::Activation::relu, out_act});
  net.init(nn::Init::pytorch_default, rng);
  return net;
}

// Column j of a workspace tensor.
float* col(nn::Tensor& t, int j) { return t.data() + size_t(j) * t.ld(); }

// ||x - y|| over dim values; the gradient direction (x - y)/||x - y|| scaled by `scale` into g
// when g is given (0 at a zero residual, where the norm has no gradient).
double norm_and_grad(const float* x, const float* y, int dim, float* g, float scale) {
  double sq = 0.0;
  for (int i = 0; i < dim; ++i) {
    const double d = double(x[i]) - double(y[i]);
    sq += d * d;
  }
  const double norm = std::sqrt(sq);
  if (g) {
    const float k = norm > 0.0 ? float(scale / norm) : 0.0f;
    for (int i = 0; i < dim; ++i) g[i] = k * (x[i] - y[i]);
  }
  return norm;
}

}  // namespace

Ssg::Ssg(const SsgOptions& options, int obs_dim, int act_dim, sdk::Rng& rng)
    : options_(options), obs_dim_(obs_dim), act_dim_(act_dim), obs_norm_(obs_dim, options.std_floor),
      act_norm_(act_dim, options.std_floor), delta_norm_(obs_dim, options.std_floor) {
  if (obs_dim <= 0 || act_dim <= 0) throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "sig: obs_dim and act_dim must be > 0");
  sim_ = make_net(obs_dim + act_dim, options.hidden, obs_dim, nn::Activation::identity, rng);
  avm_ = make_net(2 * obs_dim, options.hidden, act_dim, nn::Activation::tanh, rng);
  reward_ = RewardModel(RimOptions{options.rim, options.reward_levels, options.hidden, options.rim_lr, options.rim_weights},
                        obs_dim, rng);
  sim_opt_ = nn::Adam(sim_.params().size(), nn::AdamOptions{options.sim_lr});
  avm_opt_ = nn::Adam(avm_.params().size(), nn::AdamOptions{options.avm_lr});
}

void Ssg::standardize_next(const float* next_obs, int n) {
  rim_in_.resize(obs_dim_, n);
  for (int j = 0; j < n; ++j) obs_norm_.apply(next_obs + size_t(j) * obs_dim_, col(rim_in_, j));
}

void Ssg::forward_sim(const float* obs, const float* act, int n) {
  sim_in_.resize(obs_dim_ + act_dim_, n);
  for (int j = 0; j < n; ++j) {
    obs_norm_.apply(obs + size_t(j) * obs_dim_, col(sim_in_, j));
    act_norm_.apply(act + size_t(j) * act_dim_, col(sim_in_, j) + obs_dim_);
  }
  const ConstMatMap delta = sim_.forward(sim_ws_, sim_in_.cmap());
  pred_.resize(obs_dim_, n);
  // Residual form: s'_hat = s + mean_d + scale_d * net(.)   (mean 0, scale 1 without the option)
  for (int j = 0; j < n; ++j) {
    const float* s = obs + size_t(j) * obs_dim_;
    float* out = col(pred_, j);
    for (int i = 0; i < obs_dim_; ++i) out[i] = s[i] + delta_norm_.mean(i) + delta_norm_.scale(i) * delta(i, j);
  }
}

SsgLosses Ssg::compute(const float* obs, const float* act, const float* reward, const float* next_obs, int n,
                       bool gradients) {
  SsgLosses L;
  const float inv_n = 1.0f / float(n);

  // SIM: L_S and its gradient with respect to s'_hat.
  forward_sim(obs, act, n);
  d_pred_.resize(obs_dim_, n);
  for (int j = 0; j < n; ++j)
    L.l_s += norm_and_grad(col(pred_, j), next_obs + size_t(j) * obs_dim_, obs_dim_,
                           gradients ? col(d_pred_, j) : nullptr, inv_n);
  L.l_s /= n;

  // AVM on (s, s'_hat): L_A; its input gradient at s'_hat is added to SIM's.
  if (options_.use_avm) {
    avm_in_.resize(2 * obs_dim_, n);
    for (int j = 0; j < n; ++j) {
      obs_norm_.apply(obs + size_t(j) * obs_dim_, col(avm_in_, j));
      obs_norm_.apply(col(pred_, j), col(avm_in_, j) + obs_dim_);
    }
    const ConstMatMap a_hat = avm_.forward(avm_ws_, avm_in_.cmap());
    d_act_.resize(act_dim_, n);
    for (int j = 0; j < n; ++j)
      L.l_a += norm_and_grad(a_hat.col(j).data(), act + size_t(j) * act_dim_, act_dim_,
                             gradients ? col(d_act_, j) : nullptr, inv_n);
    L.l_a /= n;
    if (gradients) {
      d_avm_in_.resize(2 * obs_dim_, n);
      MatMap d_in = d_avm_in_.map();
      avm_.backward(avm_ws_, d_act_.cmap(), nn::GradMode::overwrite, &d_in);
      // d(std(s'_hat))/ds'_hat = 1/scale per dimension.
      for (int j = 0; j < n; ++j) {
        const float* g = col(d_avm_in_, j) + obs_dim_;
        float* d = col(d_pred_, j);
        for (int i = 0; i < obs_dim_; ++i) d[i] += g[i] / obs_norm_.scale(i);
      }
    }
  }
  // s'_hat = s + mean_d + scale_d * net(.): the net's output gradient is scale_d times s'_hat's.
  if (gradients) {
    for (int j = 0; j < n; ++j) {
      float* d = col(d_pred_, j);
      for (int i = 0; i < obs_dim_; ++i) d[i] *= delta_norm_.scale(i);
    }
    sim_.backward(sim_ws_, d_pred_.cmap(), nn::GradMode::overwrite, nullptr);
  }

  // RIM on the real next state: L_R = |r - h(s')| (levels: of the top class's level).
  standardize_next(next_obs, n);
  const RimLoss R = reward_.compute(rim_in_.cmap(), reward, n, gradients);
  L.l_r = R.l_r;
  L.rim_objective = R.objective;
  return L;
}

SsgLosses Ssg::losses(const float* obs, const float* act, const float* reward, const float* next_obs, int n) {
  if (n <= 0) throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "sig: empty batch");
  return compute(obs, act, reward, next_obs, n, true);
}

SsgLosses Ssg::evaluate(const float* obs, const float* act, const float* reward, const float* next_obs, int n) {
  if (n <= 0) throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "sig: empty batch");
  return compute(obs, act, reward, next_obs, n, false);
}

SsgLosses Ssg::update(const siglab_batch& b) {
  if (b.n == 0 || b.seq_len != 1 || int(b.obs_dim) != obs_dim_ || int(b.act_dim) != act_dim_ || !b.obs || !b.act ||
      !b.reward || !b.next_obs)
    throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "sig: training batch with missing arrays or the wrong dims");
  const int n = int(b.n);
  obs_norm_.observe(b.obs, n);
  act_norm_.observe(b.act, n);
  reward_.observe_labels(b.reward, n);
  if (options_.standardize_delta) {
    deltas_.resize(size_t(n) * obs_dim_);
    for (size_t k = 0; k < deltas_.size(); ++k) deltas_[k] = b.next_obs[k] - b.obs[k];
    delta_norm_.observe(deltas_.data(), n);
  }
  const SsgLosses L = losses(b.obs, b.act, b.reward, b.next_obs, n);
  if (!std::isfinite(L.l_ssg())) throw sdk::Error(SIGLAB_E_NUMERIC, "sig: SSG loss diverged (NaN/Inf)");
  sim_opt_.step(sim_.params(), sim_.grads());
  if (options_.use_avm) avm_opt_.step(avm_.params(), avm_.grads());
  reward_.step();
  return L;
}

void Ssg::predict_next(const float* obs, const float* act, int n, float* next_obs) {
  forward_sim(obs, act, n);
  for (int j = 0; j < n; ++j)
    std::copy_n(col(pred_, j), obs_dim_, next_obs + size_t(j) * obs_dim_);
}

void Ssg::predict_reward(const float* next_obs, int n, float* out) {
  standardize_next(next_obs, n);
  reward_.predict(rim_in_.cmap(), n, out);
}

void Ssg::save(nn::ByteWriter& w) {
  obs_norm_.save(w);
  act_norm_.save(w);
  delta_norm_.save(w);
  nn::save_params(w, sim_);
  nn::save_params(w, avm_);
  nn::save_adam(w, sim_opt_);
  nn::save_adam(w, avm_opt_);
  reward_.save(w);
}

void Ssg::load(nn::ByteReader& r) {
  obs_norm_.load(r);
  act_norm_.load(r);
  delta_norm_.load(r);
  nn::load_params(r, sim_);
  nn::load_params(r, avm_);
  nn::load_adam(r, sim_opt_);
  nn::load_adam(r, avm_opt_);
  reward_.load(r);
}

}  // namespace siglab::sig
