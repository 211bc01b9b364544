// SSG, the self-validating sample generator (paper, section 4.1; plugins/generators/sig/README.md): three networks
//   SIM f(s, a)  -> s'_hat = s + unstd_d(net_f(std(s), std(a)))   (residual form)
//   AVM g(s, s') -> a_hat  = tanh(net_g(std(s), std(s')))  (squashed to the action bounds)
//   RIM h(s')    -> r_hat  = net_h(std(s'))                (trained on (s_{t+1}, r_t)); either the
//                   paper's L1 regression or a classifier over the reward levels (reward_model.hpp)
// and their losses on a batch of real transitions, per-sample Euclidean norms averaged:
//   L_S = ||s' - f(s,a)||,  L_A = ||a - g(s, f(s,a))||,  L_R = |r - h(s')|,
//   L_SA = L_S + L_A (L_S alone without AVM),  L_ssg = L_SA + L_R.
// L_A's gradient flows into g and, through g's input s'_hat, into f: the closed loop.
// std() standardises inputs with running statistics of the real data; unstd_d (option
// standardize_delta, default on) maps SIM's output from units of the running std of s' - s back to
// state units. It is a fixed per-dimension affine map inside f, so the losses are the paper's; it
// keeps Adam's step noise on the output small next to the state change (Navigation moves 0.017
// per step in observation units: without it L_S stalled at 0.025 in sim_learns_test).
#pragma once

#include "reward_model.hpp"
#include "standardizer.hpp"

#include <siglab/nn/adam.hpp>
#include <siglab/nn/mlp.hpp>

#include <siglab/abi/batch.h>

#include <vector>

namespace siglab::sig {

struct SsgOptions {
  std::vector<int> hidden{256, 256};
  float sim_lr = 3e-4f, avm_lr = 3e-4f, rim_lr = 3e-4f;
  bool use_avm = true;
  float std_floor = 1e-3f;
  bool standardize_delta = true;
  RimKind rim = RimKind::l1;
  std::vector<float> reward_levels;  // the task's (rim = levels needs them)
  RimWeights rim_weights = RimWeights::balanced;  // levels: class weights
};

struct SsgLosses {
  double l_s = 0.0, l_a = 0.0, l_r = 0.0;
  double rim_objective = 0.0;  // what RIM's gradient is of: L_R (l1) or its cross-entropy (levels)
  double l_sa() const { return l_s + l_a; }
  double l_ssg() const { return l_sa() + l_r; }
};

class Ssg {
 public:
  Ssg() = default;
  Ssg(const SsgOptions& options, int obs_dim, int act_dim, sdk::Rng& rng);

  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }
  bool use_avm() const { return options_.use_avm; }

  // One training step on real transitions: merges the batch into the input statistics, computes
  // the losses and gradients, steps the three Adam optimisers. Returns the losses before the step.
  SsgLosses update(const siglab_batch& batch);
  // Losses and gradients (overwritten in each network's grads()) with the current statistics and
  // weights, no optimiser step. Arrays are row-major (n x dim).
  SsgLosses losses(const float* obs, const float* act, const float* reward, const float* next_obs, int n);
  // The losses alone (held-out evaluation); leaves the gradients of the last losses() call alone.
  SsgLosses evaluate(const float* obs, const float* act, const float* reward, const float* next_obs, int n);

  // s'_hat = f(s, a) for n rows into next_obs (n x obs_dim).
  void predict_next(const float* obs, const float* act, int n, float* next_obs);
  // h(s') for n rows into out (n x reward_outputs()): r_hat (l1) or level probabilities (levels).
  void predict_reward(const float* next_obs, int n, float* out);
  int reward_outputs() const { return reward_.outputs(); }

  nn::Mlp& sim() { return sim_; }
  nn::Mlp& avm() { return avm_; }
  nn::Mlp& rim() { return reward_.net(); }
  RewardModel& reward_model() { return reward_; }
  Standardizer& obs_norm() { return obs_norm_; }
  Standardizer& act_norm() { return act_norm_; }
  Standardizer& delta_norm() { return delta_norm_; }  // of s' - s

  void save(nn::ByteWriter& w);
  void load(nn::ByteReader& r);

 private:
  // Fills sim_in_ with the standardised [s; a] and runs f, leaving s'_hat in pred_.
  void forward_sim(const float* obs, const float* act, int n);
  // Fills rim_in_ with the standardised next states.
  void standardize_next(const float* next_obs, int n);
  SsgLosses compute(const float* obs, const float* act, const float* reward, const float* next_obs, int n,
                    bool gradients);

  SsgOptions options_;
  int obs_dim_ = 0, act_dim_ = 0;
  Standardizer obs_norm_, act_norm_, delta_norm_;
  nn::Mlp sim_, avm_;
  RewardModel reward_;
  nn::Adam sim_opt_, avm_opt_;

  // Workspaces, sized on first use and reused (no allocation in steady state).
  nn::MlpWorkspace sim_ws_, avm_ws_;
  nn::Tensor sim_in_, avm_in_, rim_in_;   // standardised network inputs (features x n)
  nn::Tensor pred_;                       // (obs_dim x n) s'_hat
  nn::Tensor d_pred_, d_avm_in_;          // dL/ds'_hat, dL_A/d(AVM input)
  nn::Tensor d_act_;                      // dL_A/da_hat
  std::vector<float> deltas_;             // (n x obs_dim) s' - s of the training batch
};

}  // namespace siglab::sig
