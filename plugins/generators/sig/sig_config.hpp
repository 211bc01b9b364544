// SIG's configuration: every hyperparameter of the paper's SIG is a key, and the schema's defaults
// (kSigConfigSchema, sig_config.cpp) are the paper's values (table 1 varies r_max, eps and tau by task: experiments/paper/*.json set them).
#pragma once

#include "reward_model.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <vector>

namespace siglab::sig {

// What happens to an imagined trajectory when a step's reward prediction is uncertain (eq. 8).
enum class UncertainPolicy {
  discard,  // the paper: that round of imagination yields no sample
  truncate  // option: keep the steps before the uncertain one
};

// What an imagined state outside the observation bounds the env declares becomes.
enum class BoundsPolicy {
  clip,  // each entry clamped into [obs_low, obs_high] (the tasks clamp their own states so too)
  cut,   // the trajectory ends before that step (dropped if it is the first)
  off    // no check
};

// The loss SII's schedules (H_sig, R_sig, mu_t, sigma_t, the switch) read.
enum class ScheduleLoss {
  l_ssg,       // the paper: L_ssg = L_S + L_A + L_R (l0 is its first value)
  without_l_a  // L_S + L_R while AVM still trains with SIM: AVM's pull on SIM without its loss's
               // pull on the schedules (docs/results.md, section 6: with AVM, L_A lengthens H_sig)
};

struct SigConfig {
  // SSG: SIM f(s,a), AVM g(s,s'), RIM h(s'). "3 fully connected layers with 256 hidden units"
  // (paper, appendix A) read as three Linear layers, in -> 256 -> 256 -> out, like the SAC nets.
  std::vector<int> hidden;
  float sim_lr{}, avm_lr{}, rim_lr{};
  uint32_t batch_size{};  // real transitions per SSG update
  // One SSG update every train_every timesteps (1: every timestep, the paper). SII then sees one
  // L_ssg per update, so k_consecutive and loss_window count updates, not timesteps.
  uint32_t train_every{};
  bool use_avm{};        // false: the "w/o AVM" ablation, L_SA = L_S
  float std_floor{};    // smallest std the input standardiser divides by
  bool standardize_delta{};  // SIM's output in units of the running std of s' - s (ssg.hpp)

  // RIM and the reward filter (eq. 8) over the task's reward levels.
  RimKind rim{};  // reward_model.hpp; l1 is the paper's
  RimWeights rim_weights{};  // levels: class weights in the cross-entropy
  float rim_confidence{};    // levels: probability the top level needs to label a step
  float eps0{};             // l1: half-width of eq. 8
  UncertainPolicy uncertain{};
  float holdout{};           // share of real transitions SSG never trains on (RIM's recall/precision)
  BoundsPolicy obs_bounds{};

  // SII (eqs. 11-14).
  float r_max{};     // table 1; Navigation's value as the default
  double eps{};         // mu_t threshold
  double tau{};         // sigma_t threshold
  int64_t k_consecutive{};  // K
  int64_t loss_window{};  // 0: mu/sigma over all timesteps (eq. 13); else the last N
  int64_t horizon{};      // h_env; 0: the task's horizon
  ScheduleLoss schedule_loss{};

  // Imagination: B trajectories every B timesteps (the same count on average as one per step).
  uint32_t imagine_batch{};

  // Reads a config against kSigConfigSchema; a missing key takes the schema's default (the one
  // place a default is written). Throws sdk::Error(SIGLAB_E_BAD_CONFIG) on unknown keys or values
  // out of range.
  static SigConfig from_json(const nlohmann::json& j);
  static SigConfig defaults() { return from_json(nlohmann::json::object()); }
};

// The JSON schema the plugin publishes, with every default.
extern const char* const kSigConfigSchema;

}  // namespace siglab::sig
