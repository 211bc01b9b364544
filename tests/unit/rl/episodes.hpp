// Test helper for the replay buffer tests: episodes whose transitions can be traced.
#pragma once

#include <siglab/rl/replay_buffer.hpp>

namespace siglab::test {

// Adds an episode whose obs/next_obs encode (episode, step) as episode * 100 + step (next_obs one
// more), reward -1, and ends it with MC returns at gamma 0.9.
inline void add_episode(rl::ReplayBuffer& b, int episode, int length, bool terminal, bool demo = false) {
  for (int s = 0; s < length; ++s) {
    const float o = float(episode * 100 + s), no = o + 1, a = 0.5f;
    const bool last = s == length - 1;
    b.add(&o, &a, float(-1), &no, last && terminal ? 0.0f : 1.0f, demo, false);
  }
  b.end_episode(terminal, 0.9);
}

}  // namespace siglab::test
