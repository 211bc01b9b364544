// Soft Actor-Critic (Haarnoja et al. 2018), as docs/architecture.md describes: twin critics with target
// copies, a tanh-Gaussian actor, fixed or automatically tuned temperature, and MCAC as an option
// of the shared critic target (rl/targets.hpp).
//
// One update, in the reference code's order:
//   1. y = r + mask gamma (min_i Qbar_i(s', a') - alpha log pi(a'|s')), a' ~ pi(s'); MCAC bound
//      (computed once, used by both critics)
//   2. critics: minimise sum_i mean (Q_i(s,a) - y)^2
//   3. actor (with the updated critics): minimise mean(alpha log pi(a~|s) - min_i Q_i(s,a~));
//      the critics pass only input gradients, their weight gradients are never formed
//   4. auto alpha: minimise -mean(log_alpha (log pi + target_entropy))
//   5. targets <- (1 - tau) targets + tau critics, every target_update_interval updates
#pragma once

#include "actor_critic_base.hpp"

#include <siglab/nn/tanh_gaussian.hpp>

#include <siglab/sdk/config.hpp>

#include <nlohmann/json.hpp>

#include <optional>

namespace siglab::algorithms {

struct SacConfig {
  std::vector<int> hidden;
  float actor_lr{};
  float critic_lr{};
  float alpha_lr{};
  float gamma{};
  float tau{};
  float alpha{};  // the fixed temperature, or the initial one with auto_alpha
  bool auto_alpha{};
  std::optional<float> target_entropy;  // default -|A|
  uint32_t batch_size{};
  uint32_t target_update_interval{};
  float critic_grad_clip{};  // max joint gradient norm of both critics; 0: off
  float actor_grad_clip{};   // 0: off
  bool mcac{};
  bool use_demos{};
  uint32_t pretrain_updates{};
  nn::Init actor_init{};
  nn::Init critic_init{};

  // Reads a config against Sac::config_schema; a missing key takes the schema's default (the one
  // place a default is written). Throws sdk::Error (SIGLAB_E_BAD_CONFIG) on an unknown key or a
  // value out of range.
  static SacConfig from_json(const nlohmann::json& j);
  static SacConfig defaults() { return from_json(nlohmann::json::object()); }
  // The SAC keys of a config whose schema extends SAC's (GQE, CQL), with that schema's defaults.
  static SacConfig read(const sdk::ConfigReader& r);
};

// Not final: GQE (another critic target) and CQL (a critic penalty) are SAC with one step changed,
// through the two virtual steps below.
class Sac : public ActorCriticBase<SacConfig> {
 public:
  static constexpr const char* name = "sac";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description =
      "Soft Actor-Critic: twin critics, tanh-Gaussian actor, fixed or automatic temperature; "
      "mcac=true adds the Monte Carlo lower bound on the critic target";
  static const char* const config_schema;

  explicit Sac(const sdk::Context& ctx);
  Sac(const SacConfig& config, int obs_dim, int act_dim, uint64_t seed, const siglab_host* host = nullptr);

  void act(const float* obs, uint32_t n, bool deterministic, float* act) override;
  void update(const siglab_batch& batch, const siglab_batch* demos, int64_t timestep) override;
  std::vector<uint8_t> save_state() const override;
  void load_state(std::span<const uint8_t> bytes) override;

  // The steps of update(), public for tests and the benchmark.
  struct ActorLoss { double loss; double log_pi_mean; };
  // Step 1: fills target() (1 x n).
  virtual void compute_target(const siglab_batch& batch);
  // After step 2's gradients: adds an extra critic loss's gradients to both critics and returns
  // its value (0 and nothing added for SAC).
  virtual double critic_penalty(const siglab_batch& batch);
  // Step 2 without the optimiser: the loss, and both critics' gradients (overwritten).
  CriticLoss critic_loss(const siglab_batch& batch);
  // Step 3 without the optimiser: the loss and the actor's gradients (overwritten). eps: the
  // (act_dim x n) noise, or nullptr to draw it.
  ActorLoss actor_loss(const siglab_batch& batch, const nn::ConstMatMap* eps = nullptr);

  float alpha() const { return alpha_; }

 protected:
  const char* name_of() const override { return name; }
  // The first step of every sample of b (dim x n): b's rows themselves when seq_len is 1.
  static nn::ConstMatMap first_steps(const float* rows, int dim, const siglab_batch& b);
  // Samples a ~ pi(obs) into head (actions and log-probabilities), with the given workspace.
  void sample_policy(nn::MlpWorkspace& ws, nn::ConstMatMap obs, nn::TanhGaussian& head);
  // next_value_ (1 x cols) = min_i Qbar_i(s', a') - alpha log pi(a'|s'), a' ~ pi(s'), for every
  // column of next_obs: the soft value every SAC-based target bootstraps from.
  void soft_values(nn::ConstMatMap next_obs);

  float target_entropy_;
  std::vector<float> log_alpha_, log_alpha_grad_;  // (1) with auto_alpha
  nn::Adam alpha_opt_;
  float alpha_;

  // Workspaces, as the base's: sized on first use, reused by every update.
  nn::TanhGaussian head_, act_head_;
  nn::Tensor next_value_, d_logp_, d_head_;
};

}  // namespace siglab::algorithms
