// Windows of consecutive steps drawn from a real replay buffer, for the GQE tests: a few episodes
// with terminals, timeouts, a protected demo and an imagined trajectory, sampled as the trainer samples them.
#pragma once

#include <siglab/rl/replay_buffer.hpp>

#include <siglab/sdk/random.hpp>

#include <vector>

namespace siglab::test {

struct WindowBatch {
  rl::ReplayBuffer buffer;
  rl::BatchStorage storage;
  siglab_batch view{};

  WindowBatch(uint32_t n, uint32_t seq_len, uint32_t obs_dim, uint32_t act_dim, uint64_t seed)
      : buffer(obs_dim, act_dim, 4096) {
    sdk::Rng rng(seed);
    std::vector<float> obs(obs_dim), next(obs_dim), act(act_dim);
    auto fill = [&](std::vector<float>& v) {
      for (float& x : v) x = static_cast<float>(rng.uniform(-1.0, 1.0));
    };
    for (int episode = 0; episode < 12; ++episode) {
      const int length = 3 + episode % 7;
      const bool terminal = episode % 3 == 0;
      fill(obs);
      for (int t = 0; t < length; ++t) {
        fill(act);
        fill(next);
        const bool last = t + 1 == length;
        buffer.add(obs.data(), act.data(), static_cast<float>(rng.uniform(-1.0, 1.0)), next.data(),
                   last && terminal ? 0.0f : 1.0f, episode == 0, false);
        obs = next;
      }
      buffer.end_episode(terminal, 0.99);
      if (episode == 0) buffer.protect_stored();
    }
    // One imagined trajectory: stored as an episode, without Monte Carlo returns.
    fill(obs);
    for (int t = 0; t < 6; ++t) {
      fill(act);
      fill(next);
      buffer.add(obs.data(), act.data(), -0.5f, next.data(), 1.0f, false, true);
      obs = next;
    }
    buffer.end_episode(false, -1.0);
    storage.resize(n, seq_len, obs_dim, act_dim);
    buffer.sample_into(rng, n, seq_len, storage, 0);
    view = storage.view();
  }
};

}  // namespace siglab::test
