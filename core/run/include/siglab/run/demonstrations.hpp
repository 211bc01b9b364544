// One episode of an env's scripted demonstrator, recorded step by step. Used by the trainer (to
// seed the replay buffer of algorithms that want demos) and by `siglab demo`.
#pragma once

#include <siglab/plugin/instances.hpp>

#include <cstdint>
#include <vector>

namespace siglab::run {

struct DemoEpisode {
  std::vector<float> obs, act, reward, next_obs, mask;  // act normalised to [-1,1], as stored
  int64_t length = 0;
  double ret = 0.0;
  bool success = false;
  bool terminal = false;  // ended by a true terminal (not the horizon)
};

// Resets env with seed and follows env.demo_act until the episode ends or the horizon.
DemoEpisode run_demo_episode(plugin::EnvInstance& env, uint64_t seed);

// Actions cross the algorithm ABI in [-1,1]; envs take them in their own bounds.
void to_env_units(const sdk::EnvSpec& spec, const float* normalised, float* env_units);
void to_normalised(const sdk::EnvSpec& spec, const float* env_units, float* normalised);

}  // namespace siglab::run
