// Twin Delayed DDPG (Fujimoto et al. 2018), as docs/architecture.md describes: twin critics with target
// copies, a deterministic tanh actor with a target copy, target policy smoothing, delayed actor and
// target updates, and MCAC as an option of the shared critic target (rl/targets.hpp).
//
// One update:
//   1. a' = clip(pibar(s') + clip(N(0, sigma^2), -c, c), -1, 1); y = r + mask gamma min_i Qbar_i(s', a');
//      MCAC bound (computed once, used by both critics)
//   2. critics: minimise sum_i mean (Q_i(s,a) - y)^2
//   3. every policy_delay-th update: actor minimises -mean Q1(s, pi(s)) (Q1 passes only input
//      gradients), then actor and critic targets move by tau
#pragma once

#include "actor_critic_base.hpp"

#include <siglab/sdk/config.hpp>

#include <nlohmann/json.hpp>


namespace siglab::algorithms {

struct Td3Config {
  std::vector<int> hidden;
  float actor_lr{};
  float critic_lr{};
  float gamma{};
  float tau{};
  float policy_noise{};       // std of the target smoothing noise
  float noise_clip{};         // its clip
  float exploration_noise{};  // std of the acting noise
  uint32_t policy_delay{};       // critic updates per actor (and target) update
  uint32_t batch_size{};
  float critic_grad_clip{};   // 0: off
  float actor_grad_clip{};    // 0: off
  bool mcac{};
  bool use_demos{};
  uint32_t pretrain_updates{};
  nn::Init init{};

  // Values: the schema (Td3::config_schema), the one place a default is written.
  static Td3Config from_json(const nlohmann::json& j);
  static Td3Config defaults() { return from_json(nlohmann::json::object()); }
  // The TD3 keys of a config whose schema extends TD3's (OEFD), with that schema's defaults.
  static Td3Config read(const sdk::ConfigReader& r);
};

// Not final: OEFD is TD3 with a behaviour-cloning term on the actor (the virtual step below).
class Td3 : public ActorCriticBase<Td3Config> {
 public:
  static constexpr const char* name = "td3";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description =
      "TD3: twin critics, deterministic tanh actor, target policy smoothing, delayed actor updates; "
      "mcac=true adds the Monte Carlo lower bound on the critic target";
  static const char* const config_schema;

  explicit Td3(const sdk::Context& ctx);
  Td3(const Td3Config& config, int obs_dim, int act_dim, uint64_t seed, const siglab_host* host = nullptr);

  void act(const float* obs, uint32_t n, bool deterministic, float* act) override;
  void update(const siglab_batch& batch, const siglab_batch* demos, int64_t timestep) override;
  std::vector<uint8_t> save_state() const override;
  void load_state(std::span<const uint8_t> bytes) override;

  // The steps of update(), public for tests and the benchmark.
  void compute_target(const siglab_batch& batch);
  CriticLoss critic_loss(const siglab_batch& batch);
  // The actor loss -mean Q1(s, pi(s)) and the actor's gradients (overwritten).
  double actor_loss(const siglab_batch& batch);
  // After actor_loss: adds an extra actor loss's gradients to the actor and returns its value
  // (0 and nothing added for TD3). demos: the host's demo batch, or nullptr.
  virtual double actor_penalty(const siglab_batch* demos);

  // The smoothed target actions a' (act_dim x n) of the last compute_target.
  nn::ConstMatMap next_action() const { return next_action_.map(); }
  nn::Mlp& target_actor() { return target_actor_; }

 protected:
  const char* name_of() const override { return name; }

  nn::Mlp target_actor_;
  double last_actor_loss_ = 0.0;

  nn::MlpWorkspace target_actor_ws_;
  nn::Tensor next_action_;
};

}  // namespace siglab::algorithms
