// siglab nn: the twin critics every algorithm here shares (SAC, TD3 and the three built on them):
// two Q-functions Q_1, Q_2 with target copies Qbar_i and one Adam each (docs/architecture.md, "The algorithms, and what they share").
//
//   target_min      min_i Qbar_i(s', a')                    the bootstrap of every target
//   mse             sum_i mean (Q_i(s,a) - y)^2              gradients of both critics overwritten
//   step            joint gradient-norm clip, one Adam step per critic
//   soft_update     Qbar_i <- (1 - tau) Qbar_i + tau Q_i
//   action_grad     dL/da for an actor loss on min_i Q_i (SAC) or on Q_1 alone (TD3); the critics
//                   pass only input gradients, their parameter gradients are never formed
//
// Extra critic losses (CQL's conservative term) add their gradients to critic(i) before step().
#pragma once

#include <siglab/nn/adam.hpp>
#include <siglab/base/bytes.hpp>
#include <siglab/nn/init.hpp>
#include <siglab/nn/q_function.hpp>

#include <siglab/base/random.hpp>

#include <array>
#include <vector>

namespace siglab::nn {

class TwinCritic {
 public:
  struct Loss {
    double loss;    // sum over both critics of the mean squared error
    double q_mean;  // mean of Q_1 and Q_2 over the batch
  };
  enum class Reduce { min, first };  // min_i Q_i (SAC) or Q_1 (TD3)

  TwinCritic() = default;
  // Initialises Q_1 then Q_2 from rng (in that order: seeds give the same networks as before the
  // helper existed), targets as copies.
  TwinCritic(int obs_dim, int act_dim, const std::vector<int>& hidden, Init init, float lr, sdk::Rng& rng);

  // min_i Qbar_i(obs, act) (1 x n): valid until the next call.
  ConstMatMap target_min(ConstMatMap obs, ConstMatMap act);
  // The MSE against y (1 x n) and both critics' gradients (overwritten).
  Loss mse(ConstMatMap obs, ConstMatMap act, ConstMatMap y);
  // Clips both critics' gradients to a joint norm of max_grad_norm (0: no clip), then steps both.
  void step(float max_grad_norm);
  void soft_update(float tau);

  // dL/da (act_dim x n) of L = weight * sum_j R(Q(s_j, a_j)), R = min_i Q_i (Q_1 on ties) or Q_1;
  // *q_sum receives sum_j R(...). The view lives until the next call.
  ConstMatMap action_grad(ConstMatMap obs, ConstMatMap act, float weight, Reduce reduce, double* q_sum);

  QFunction& critic(int i) { return critics_[i]; }
  QFunction& target(int i) { return targets_[i]; }
  const QFunction& critic(int i) const { return critics_[i]; }

  // Checkpoint parts, kept apart so each algorithm keeps its byte layout: the networks
  // (Q_1, Qbar_1, Q_2, Qbar_2), then the two optimisers.
  void save_networks(ByteWriter& w) const;
  void load_networks(ByteReader& r);
  void save_optimisers(ByteWriter& w) const;
  void load_optimisers(ByteReader& r);

 private:
  // action_grad's Reduce::min: both critics over the whole batch, or each over its own columns.
  void min_grad_whole_batch(ConstMatMap q1, ConstMatMap q2, float weight);
  void min_grad_own_columns(ConstMatMap q1, ConstMatMap q2, float weight);

  std::array<QFunction, 2> critics_, targets_;
  std::array<Adam, 2> opts_;
  std::array<QWorkspace, 2> ws_, target_ws_;
  Tensor input_;  // [obs; act] of the last call, shared by both critics (their backward reads it)
  // action_grad's columns where critic i is the minimum, and their copies for its backward.
  std::array<std::vector<int>, 2> picked_;
  std::array<Tensor, 2> picked_input_;
  std::array<QWorkspace, 2> picked_ws_;
  int picked_capacity_ = 0;  // the columns those are sized for
  Tensor value_, dq_, d_action_;
};

}  // namespace siglab::nn
