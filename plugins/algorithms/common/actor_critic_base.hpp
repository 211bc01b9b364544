// The state and the plumbing SAC and TD3 (and so GQE, CQL and OEFD) share around their update
// math: the config, the task's dimensions, host and random stream, the actor with its optimiser,
// the twin critics, the critic target y, and the accessors tests read them through. The update
// steps themselves stay in sac.cpp and td3.cpp, where the math differs.
#pragma once

#include "actor_critic.hpp"

#include <siglab/nn/adam.hpp>
#include <siglab/nn/matrix.hpp>
#include <siglab/nn/mlp.hpp>
#include <siglab/nn/param_ops.hpp>
#include <siglab/nn/twin_critic.hpp>

#include <siglab/rl/targets.hpp>

#include <siglab/sdk/components.hpp>
#include <siglab/sdk/random.hpp>

#include <cmath>
#include <cstdint>
#include <span>
#include <string>

namespace siglab::algorithms {

// Config: SacConfig or Td3Config (the keys of kActorCriticSchemaKeys, read by
// read_actor_critic_keys).
template <class Config>
class ActorCriticBase : public sdk::Algorithm {
 public:
  struct CriticLoss { double loss; double q_mean; };

  // seq_len 1; GQE widens it (and check_batch with it) by overriding info().
  sdk::AlgorithmInfo info() const override { return actor_critic_info(config_, 1); }

  nn::ConstMatMap target() const { return y_.map(); }
  nn::Mlp& actor() { return actor_; }
  nn::QFunction& critic(int i) { return critics_.critic(i); }
  nn::QFunction& target_critic(int i) { return critics_.target(i); }
  const Config& config() const { return config_; }
  int64_t updates() const { return updates_; }

 protected:
  // Only the scalars: the derived constructor builds the networks, in its own order of draws from
  // rng_ (the golden tests pin it). who: the plugin's name for the error.
  ActorCriticBase(const Config& config, int obs_dim, int act_dim, uint64_t seed, const siglab_host* host,
                  const char* who)
      : config_(config), obs_dim_(obs_dim), act_dim_(act_dim), host_(host), rng_(seed) {
    if (obs_dim <= 0 || act_dim <= 0)
      throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, std::string(who) + ": obs_dim and act_dim must be > 0");
  }

  // The plugin's name for messages ("sac", "gqe", "td3", ...).
  virtual const char* name_of() const = 0;
  // The batch update() reads: the task's dimensions and info()'s window length.
  void check_batch(const siglab_batch& b) const {
    check_actor_critic_batch(b, obs_dim_, act_dim_, info().seq_len, config_.mcac, name_of());
  }
  // Throws SIGLAB_E_NUMERIC ("<name>: <which> loss diverged") on a NaN or infinite loss.
  void require_finite_loss(double loss, const char* which) const {
    if (!std::isfinite(loss))
      throw sdk::Error(SIGLAB_E_NUMERIC, std::string(name_of()) + ": " + which + " loss diverged (NaN/Inf)");
  }
  // y_ (1 x n) = r + mask gamma next_value over b's n rows, bounded below by their Monte Carlo
  // returns with MCAC (rl::critic_target): how SAC and TD3 end compute_target, once they have
  // the bootstrap value of every next state (next_value, n floats).
  void td_target(const siglab_batch& b, const float* next_value) {
    const auto column = [&b](const float* p) { return std::span<const float>(p, b.n); };
    y_.resize(1, static_cast<int>(b.n));
    rl::critic_target(column(b.reward), column(b.mask), column(next_value),
                      config_.mcac ? column(b.mc_return) : std::span<const float>{},
                      rl::TargetOptions{config_.gamma, config_.mcac}, {y_.data(), b.n});
  }
  // One optimiser step on the actor's gradients, clipped first when actor_grad_clip is set.
  void step_actor() {
    if (config_.actor_grad_clip > 0) nn::clip_grad_norm({actor_.grads()}, config_.actor_grad_clip);
    actor_opt_.step(actor_.params(), actor_.grads());
  }

  Config config_;
  int obs_dim_, act_dim_;
  sdk::Host host_;
  sdk::Rng rng_;

  nn::Mlp actor_;
  nn::TwinCritic critics_;
  nn::Adam actor_opt_;
  int64_t updates_ = 0;

  // Workspaces, sized on first use and reused by every update (no allocation in steady state):
  // actor_ws_ for the update's passes, act_ws_ for act().
  nn::MlpWorkspace actor_ws_, act_ws_;
  nn::Tensor y_;  // the critic target (1 x n) of the last compute_target
};

}  // namespace siglab::algorithms
