// MBPO's rollouts (official fake_env.py and mbpo.py `_rollout_model`): from real start states the
// policy acts, and for every row one elite chosen at random (TS1) predicts (s' - s, r) as a sample
// of its Gaussian (or its mean when deterministic). A trajectory ends
//   - at a terminal: the predicted reward's nearest task reward level is a terminal one (stored
//     with mask 0, the step kept);
//   - before a step whose state is non-finite, or (obs_bounds cut) outside the task's declared
//     observation bounds (a guard official MBPO writes per task, by hand); with obs_bounds clip,
//     the default, such a state is clamped into the bounds, as the tasks clamp their own states;
//   - before a step whose ensemble disagreement passes max_disagreement (option; 0: off);
//   - after `length` steps.
// Disagreement of a row: the std over the elites of their mean next state, averaged over state
// entries. Each trajectory with at least one step goes to the sink, one append each.
#pragma once

#include "ensemble_training.hpp"
#include "gaussian_ensemble.hpp"

#include <siglab/base/random.hpp>
#include <siglab/nn/matrix.hpp>

#include <cstdint>
#include <functional>
#include <vector>

namespace siglab::mbpo {

struct RolloutTask {
  int obs_dim = 0, act_dim = 0;
  std::vector<float> reward_levels;     // empty: continuous reward, no terminal ever predicted
  std::vector<uint8_t> level_terminal;  // (levels)
  std::vector<float> obs_low, obs_high; // (obs_dim each) or empty
  bool clip_to_bounds = true;           // false: a state outside the bounds ends the rollout
};

struct RolloutStats {
  int64_t starts = 0;
  int64_t transitions = 0;
  int64_t terminal = 0;          // trajectories ended by a predicted terminal
  int64_t cut_disagreement = 0;  // ended before a step past max_disagreement
  int64_t cut_invalid = 0;       // ended before a non-finite (or, cutting, out-of-bounds) state
  int64_t clipped = 0;           // stored steps whose next state was clamped into the bounds
  std::vector<double> disagreement_sum;  // (length) per step: summed over the rows alive there
  std::vector<int64_t> alive;            // (length) rows that reached the step
};

// What the rollout needs from the host: the policy on n observations (n x obs_dim) and the sink.
struct TrajectoryOut {
  const float *obs, *act, *reward, *next_obs, *mask;
  uint32_t n;
};
using ActFn = std::function<void(const float* obs, uint32_t n, float* act)>;
using AppendFn = std::function<void(const TrajectoryOut&)>;

class ModelRollout {
 public:
  explicit ModelRollout(RolloutTask task) : task_(std::move(task)) {}

  // Rolls `n` start states (n x obs_dim) for up to `length` steps; adds to stats.
  void run(GaussianEnsemble& ensemble, const InputScaler& scaler, const std::vector<int>& elites,
           const float* starts, uint32_t n, uint32_t length, bool deterministic, float max_disagreement,
           const ActFn& act, const AppendFn& append, sdk::Rng& rng, RolloutStats& stats);

  // The terminal flag of the reward level nearest r (false on a continuous task).
  bool terminal(float r) const;

 private:
  // False when s must end the rollout; clamps it into the bounds when clipping (*clipped set).
  bool keep_state(float* s, bool* clipped) const;

  RolloutTask task_;
  // Trajectory i's step k is row i * length + k (row-major).
  std::vector<float> obs_, act_, reward_, next_obs_, mask_;
  std::vector<uint32_t> steps_, alive_;
  std::vector<float> cur_, cur_act_, states_, inputs_, scaled_;  // per step: (m x dim)
  std::vector<nn::Tensor> means_, logvars_;
};

}  // namespace siglab::mbpo
