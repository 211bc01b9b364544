// Imagination (Algorithm 1, lines 7-10): roll the current policy (stochastic actions) through SIM
// from real start states for up to H_sig steps, label each step with the filtered RIM reward, and
// hand each trajectory that survives to the host's sink, one append per trajectory, in time order.
// B trajectories run side by side, so every network call is one batched forward pass.
#pragma once

#include "reward_filter.hpp"
#include "sig_config.hpp"
#include "ssg.hpp"

#include <siglab/sdk/callbacks.hpp>

#include <cstdint>
#include <vector>

namespace siglab::sig {

// What one round (or a log period, summed) made and threw away.
struct ImagineCounts {
  int64_t trajectories = 0;         // appended to the sink
  int64_t transitions = 0;          // steps in them
  int64_t rejected_uncertain = 0;   // trajectories dropped: a reward outside every level's eps0
  int64_t rejected_nonfinite = 0;   // trajectories dropped: SIM or the policy produced NaN/Inf
  int64_t truncated_uncertain = 0;  // trajectories cut before an uncertain step (option truncate)
  int64_t terminal = 0;             // trajectories ended by a terminal level (mask 0)
  int64_t rejected_out_of_bounds = 0;   // obs_bounds cut: dropped, the first step left the bounds
  int64_t truncated_out_of_bounds = 0;  // obs_bounds cut: cut before a step that left them
  int64_t clipped_steps = 0;            // obs_bounds clip: steps with an entry clamped
};

class Imaginer {
 public:
  Imaginer(int obs_dim, int act_dim, UncertainPolicy policy)
      : obs_dim_(obs_dim), act_dim_(act_dim), uncertain_(policy), trajectory_(uint32_t(obs_dim), uint32_t(act_dim)) {}
  // The env's observation bounds (obs_dim each; empty: none) and what a state outside them becomes.
  void set_bounds(std::vector<float> low, std::vector<float> high, BoundsPolicy policy);

  // starts: (b x obs_dim) real states. horizon 0 imagines nothing.
  ImagineCounts run(Ssg& ssg, const RewardFilter& filter, const float* starts, uint32_t b, uint32_t horizon,
                    const sdk::Policy& policy, const sdk::TransitionSink& sink);
  // Steps of the last run's appended trajectories labelled with each reward level (levels of the
  // filter; empty for a continuous task).
  const std::vector<int64_t>& level_steps() const { return level_steps_; }

 private:
  void reserve(uint32_t b, uint32_t horizon);
  // Applies the bounds policy to one predicted state; false when it must end the trajectory.
  bool keep_in_bounds(float* state, ImagineCounts& c) const;

  int obs_dim_, act_dim_;
  UncertainPolicy uncertain_;
  std::vector<float> low_, high_;
  BoundsPolicy bounds_ = BoundsPolicy::off;
  std::vector<int64_t> level_steps_;
  // Trajectory i's step k lives at row i*horizon + k of these (rows x dim, row-major).
  std::vector<float> obs_, act_, reward_, next_obs_, mask_;
  sdk::ImaginedTrajectory trajectory_;
  std::vector<uint32_t> length_;
  std::vector<uint8_t> dropped_;
  // The active trajectories' current states and one step's outputs (m x dim).
  std::vector<float> cur_, step_obs_, step_act_, step_next_, step_reward_;
  std::vector<uint32_t> active_, still_;
  std::vector<int> level_;         // (rows) each stored step's level index (-1: continuous)
  std::vector<uint8_t> in_bounds_;  // (b) this step's state passed the bounds policy
};

}  // namespace siglab::sig
