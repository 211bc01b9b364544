// MBPO as a siglab generator (plugins/generators/mbpo/README.md). Per timestep the host calls
//   train(real)   every train_every timesteps: the ensemble retrains on the real buffer
//   advise()      the policy batch's imagined share (1 - real_ratio), the policy updates per
//                 timestep, the imagined buffer's capacity (retain_epochs of rollouts), and the
//                 elites' holdout MSE as the model loss; MBPO never asks to cut interaction
//   imagine(...)  after each retrain: rollouts_per_step x train_every rollouts from real states
#pragma once

#include "ensemble_training.hpp"
#include "gaussian_ensemble.hpp"
#include "mbpo_config.hpp"
#include "model_rollout.hpp"

#include <siglab/sdk/callbacks.hpp>
#include <siglab/sdk/components.hpp>
#include <siglab/sdk/random.hpp>

#include <string>
#include <vector>

namespace siglab::mbpo {

class Mbpo final : public sdk::Generator {
 public:
  static constexpr const char* name = "mbpo";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description =
      "Model-Based Policy Optimization: a probabilistic ensemble with elites, branched rollouts from real states "
      "on a linear length schedule, 20 policy updates per env step on 95% model data";
  static const char* const config_schema;

  explicit Mbpo(const sdk::Context& ctx);
  Mbpo(const MbpoConfig& config, const sdk::EnvSpec& spec, uint64_t seed, const siglab_host* host = nullptr);

  void train(const sdk::Sampler& real, int64_t timestep) override;
  sdk::Advice advise(int64_t timestep) override;
  void imagine(const sdk::Sampler& starts, const sdk::Policy& policy, const sdk::TransitionSink& sink,
               int64_t timestep) override;
  std::vector<uint8_t> save_state() const override;
  void load_state(std::span<const uint8_t> bytes) override;

  const MbpoConfig& config() const { return config_; }
  GaussianEnsemble& ensemble() { return ensemble_; }
  const std::vector<int>& elites() const { return elites_; }
  const TrainingResult& last_training() const { return last_; }
  const RolloutStats& last_rollout() const { return rollout_stats_; }
  // The rollout length now: the schedule at the current env-step epoch.
  uint32_t rollout_length() const;

 private:
  // The real buffer as (x, y) rows: in insertion order where the host can read it, else every
  // transition once in random order. Splits off the holdout.
  void read_real(const sdk::Sampler& real);
  int64_t env_steps(int64_t timestep) const;

  MbpoConfig config_;
  int obs_dim_, act_dim_;
  sdk::Host host_;
  sdk::Rng rng_;
  GaussianEnsemble ensemble_;
  InputScaler scaler_;
  ModelRollout rollout_;
  std::vector<int> elites_;
  TrainingResult last_;
  RolloutStats rollout_stats_;
  int64_t retrains_ = 0;
  int64_t last_timestep_ = 0;
  bool rollout_due_ = false;  // a retrain happened this timestep and its rollouts are still to come
  std::vector<float> x_, y_, hold_x_, hold_y_;
  std::vector<std::string> disagreement_keys_;
  sdk::ImaginedTrajectory trajectory_;
};

}  // namespace siglab::mbpo
