// SIG as a siglab generator: per timestep the host calls
//   train(real)   one SSG update on a batch of real transitions; SII observes L_ssg
//   advise()      H_sig, R_sig, switch readiness, L_ssg, mu_t, sigma_t
//   imagine(...)  B imagined trajectories every B timesteps, H_sig steps each at most
// and it reports every scalar plugins/generators/sig/README.md lists (keys under sig/, period means by the host) and
// the event l0.
#pragma once

#include "holdout.hpp"
#include "imagination.hpp"
#include "reward_filter.hpp"
#include "sig_config.hpp"
#include "sii.hpp"
#include "ssg.hpp"

#include <siglab/sdk/components.hpp>
#include <siglab/sdk/random.hpp>

namespace siglab::sig {

class Sig final : public sdk::Generator {
 public:
  static constexpr const char* name = "sig";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description =
      "Sample-Imagined Generator: SIM/AVM/RIM (SSG) with the reward filter, and adaptive imagined "
      "length, sample ratio and switch time (SII)";
  static const char* const config_schema;

  explicit Sig(const sdk::Context& ctx);
  Sig(const SigConfig& config, const sdk::EnvSpec& spec, uint64_t seed, const siglab_host* host = nullptr);

  void train(const sdk::Sampler& real, int64_t timestep) override;
  sdk::Advice advise(int64_t timestep) override;
  void imagine(const sdk::Sampler& starts, const sdk::Policy& policy, const sdk::TransitionSink& sink,
               int64_t timestep) override;
  std::vector<uint8_t> save_state() const override;
  void load_state(std::span<const uint8_t> bytes) override;

  const SigConfig& config() const { return config_; }
  Ssg& ssg() { return ssg_; }
  const Sii& sii() const { return sii_; }
  const SsgLosses& last_losses() const { return last_; }
  const ImagineCounts& totals() const { return totals_; }  // since the start of the run

 private:
  SigConfig config_;
  int obs_dim_, act_dim_;
  sdk::Host host_;
  sdk::Rng rng_;
  Ssg ssg_;
  Sii sii_;
  RewardFilter filter_;
  Imaginer imaginer_;
  SsgLosses last_;
  ImagineCounts totals_;
  int64_t updates_ = 0;
  uint32_t pending_ = 0;  // timesteps since the last imagination batch
  std::vector<float> starts_;
  Holdout holdout_;
  LevelKeys keys_;
  std::vector<float> levels_;  // the task's reward levels (the l0 event names them)
};

}  // namespace siglab::sig
