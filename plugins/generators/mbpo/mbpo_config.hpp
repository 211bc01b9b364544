// MBPO's configuration (Janner et al. 2019, "When to trust your model"). The schema's defaults
// (kMbpoConfigSchema, mbpo_config.cpp) are the official code's (jannerm/mbpo: examples/config/,
// mbpo/models/constructor.py, bnn.py; ../../shared/reference/generators.md tabulates them), except
// where a comment says otherwise.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace siglab::mbpo {

// Which real transitions the ensemble is scored on (early stopping, elites).
enum class HoldoutKind {
  random,  // a random 20% (official MBPO)
  recent   // the most recent 20% (a test of how the model extrapolates to the newest data)
};

struct MbpoConfig {
  // The ensemble: `members` probabilistic MLPs in -> hidden (SiLU) -> 2 x (obs_dim + 1), each
  // predicting the mean and log-variance of (s' - s, r); `elites` of them, the best on the
  // holdout, make the rollouts.
  uint32_t members{}, elites{};
  std::vector<int> hidden;
  std::vector<float> weight_decay;  // one per Linear layer (hidden.size() + 1)
  float lr{};
  uint32_t batch_size{};
  float bound_penalty{};  // 0.01 (sum max_logvar - sum min_logvar) in the loss

  // Training: every train_every timesteps, on the whole real buffer less the holdout.
  uint32_t train_every{};
  float holdout_ratio{};
  uint32_t max_holdout{};
  HoldoutKind holdout{};
  uint32_t patience{};     // epochs without a member improving by `improvement` before stopping
  float improvement{};     // relative holdout improvement that counts (1%)
  uint32_t max_epochs{};   // 0: no cap (official); a cap bounds the CPU a retrain takes

  // Rollouts: rollouts_per_step x train_every real start states after each retrain, of a length
  // following [start_epoch, end_epoch, min_length, max_length] linearly in env-step epochs.
  uint32_t rollouts_per_step{};
  std::array<int64_t, 4> rollout_schedule{};
  uint32_t epoch_length{};
  uint32_t retain_epochs{};  // the imagined buffer keeps this many epochs of rollouts
  bool deterministic{};      // rollouts use the elites' means instead of sampling
  float max_disagreement{};  // > 0: a rollout ends before a step whose ensemble spread passes it
  bool clip_to_bounds{};     // obs_bounds clip (true) or cut: a predicted state outside the task's bounds
  uint32_t rollout_chunk{};  // start states rolled out side by side (memory bound, not a result)

  // The policy's side.
  float real_ratio{};          // share of each policy batch from real data
  uint32_t updates_per_step{}; // policy updates per timestep (UTD)

  static MbpoConfig from_json(const nlohmann::json& j);
  static MbpoConfig defaults() { return from_json(nlohmann::json::object()); }
};

extern const char* const kMbpoConfigSchema;

}  // namespace siglab::mbpo
