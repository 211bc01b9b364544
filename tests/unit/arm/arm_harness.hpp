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

namespace siglab::test {

// Steps a task 10 seeded random steps, saves it, loads the checkpoint into a fresh instance and
// steps both 10 more with the same actions: true if their observations agree bit for bit.
template <class Task>
bool checkpoint_round_trip(uint64_t seed) {
  Task a{default_context()}, b{default_context()};
  const uint32_t obs_dim = a.spec().obs_dim;
  std::vector<float> oa(obs_dim), ob(obs_dim), act(7);
  sdk::Rng rng(seed);
  a.reset(seed, oa);
  for (int t = 0; t < 10; ++t) {
    for (float& x : act) x = static_cast<float>(rng.uniform(-1.0, 1.0));
    a.step(act, oa);
  }
  b.load_state(a.save_state());
  for (int t = 0; t < 10; ++t) {
    for (float& x : act) x = static_cast<float>(rng.uniform(-1.0, 1.0));
    a.step(act, oa);
    b.step(act, ob);
    if (std::memcmp(oa.data(), ob.data(), obs_dim * sizeof(float)) != 0) return false;
  }
  return true;
}

}  // namespace siglab::test
