// Test helpers for the arm tasks, on top of the ODE tasks' env harness.
#pragma once

#include "env_harness.hpp"

namespace siglab::test {

// Hash of the first env's observations over `steps` seeded random steps from reset(seed), with a
// second env stepped (on its own seed) between each of them. Pass the same env twice to step it
// alone. Stops early when the first env's episode ends.
inline uint64_t interleaved_hash(CEnv& env, CEnv& other, uint64_t seed, int steps) {
  sdk::Rng rng(seed), other_rng(seed + 1);
  if (env.reset(seed) != SIGLAB_OK) throw std::runtime_error(env.last_error());
  if (&other != &env && other.reset(seed + 1) != SIGLAB_OK) throw std::runtime_error(other.last_error());
  uint64_t h = fnv1a(env.obs.data(), env.obs.size() * sizeof(float));
  for (int t = 0; t < steps && !env.ended(); ++t) {
    env.random_action(rng);
    if (env.step() != SIGLAB_OK) throw std::runtime_error(env.last_error());
    h = fnv1a(env.obs.data(), env.obs.size() * sizeof(float), h);
    if (&other != &env && !other.ended()) {
      other.random_action(other_rng);
      if (other.step() != SIGLAB_OK) throw std::runtime_error(other.last_error());
    }
  }
  return h;
}

}  // namespace siglab::test
