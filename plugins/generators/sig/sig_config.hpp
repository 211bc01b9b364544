// SIG's configuration: every hyperparameter of spec/sig.md is a key, and the defaults are the
// paper's values (table 1 varies r_max, eps and tau by task: experiments/paper/*.json set them).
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

struct SigConfig {
  // SSG: SIM f(s,a), AVM g(s,s'), RIM h(s'). "3 fully connected layers with 256 hidden units"
  // (paper, appendix A) read as three Linear layers, in -> 256 -> 256 -> out, like the SAC nets.
  std::vector<int> hidden{256, 256};
  float sim_lr = 3e-4f, avm_lr = 3e-4f, rim_lr = 3e-4f;
  uint32_t batch_size = 256;  // real transitions per SSG update
  // One SSG update every train_every timesteps (1: every timestep, the paper). SII then sees one
  // L_ssg per update, so k_consecutive and loss_window count updates, not timesteps.
  uint32_t train_every = 1;
  bool use_avm = true;        // false: the "w/o AVM" ablation, L_SA = L_S
  float std_floor = 1e-3f;    // smallest std the input standardiser divides by
  bool standardize_delta = true;  // SIM's output in units of the running std of s' - s (ssg.hpp)

  // RIM and the reward filter (eq. 8) over the task's reward levels.
  RimKind rim = RimKind::levels;  // reward_model.hpp; l1 is the paper's
  RimWeights rim_weights = RimWeights::balanced;  // levels: class weights in the cross-entropy
  float rim_confidence = 0.9f;    // levels: probability the top level needs to label a step
  float eps0 = 0.01f;             // l1: half-width of eq. 8
  UncertainPolicy uncertain = UncertainPolicy::discard;
  float holdout = 0.1f;           // share of real transitions SSG never trains on (RIM's recall/precision)
  BoundsPolicy obs_bounds = BoundsPolicy::clip;

  // SII (eqs. 11-14).
  float r_max = 0.125f;     // table 1; Navigation's value as the default
  double eps = 0.5;         // mu_t threshold
  double tau = 0.2;         // sigma_t threshold
  int64_t k_consecutive = 1000;  // K
  int64_t loss_window = 0;  // 0: mu/sigma over all timesteps (eq. 13); else the last N
  int64_t horizon = 0;      // h_env; 0: the task's horizon

  // Imagination: B trajectories every B timesteps (the same count on average as one per step).
  uint32_t imagine_batch = 1;

  // Reads a config validated against config_schema (missing keys take the defaults above).
  // Throws sdk::Error(SIGLAB_E_BAD_CONFIG) on unknown keys or values out of range.
  static SigConfig from_json(const nlohmann::json& j);
};

// The JSON schema the plugin publishes (defaults = the values above).
extern const char* const kSigConfigSchema;

}  // namespace siglab::sig
