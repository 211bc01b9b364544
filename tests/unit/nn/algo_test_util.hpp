// Helpers of the SAC/TD3 tests: a synthetic replay batch (random transitions with the ABI's
// layout) and small configs.
#pragma once

#include <siglab/abi/batch.h>
#include <siglab/rl/replay_buffer.hpp>
#include <siglab/sdk/random.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace siglab::test {

// The arrays are rl::BatchStorage's (the layout the host's sampler fills); `view` is their
// siglab_batch, taken again by refresh() after a test edits them.
struct FakeBatch : rl::BatchStorage {
  siglab_batch view{};

  FakeBatch(uint32_t n, uint32_t obs_dim, uint32_t act_dim, uint64_t seed) {
    resize(n, 1, obs_dim, act_dim);
    sdk::Rng rng(seed);
    auto fill = [&](std::vector<float>& v, double lo, double hi) {
      for (float& x : v) x = static_cast<float>(rng.uniform(lo, hi));
    };
    fill(obs, -1.0, 1.0);
    fill(act, -1.0, 1.0);
    fill(reward, -1.0, 0.0);
    fill(next_obs, -1.0, 1.0);
    mask.assign(n, 1.0f);
    for (uint32_t i = 0; i < n; ++i) {
      if (i % 7 == 3) mask[i] = 0.0f;  // a few true terminals
      // Known returns on most rows, NaN (imagined / unfinished) on some, a few large ones.
      mc_return[i] = i % 5 == 1 ? std::numeric_limits<float>::quiet_NaN()
                                : static_cast<float>(i % 3 == 0 ? 50.0 : rng.uniform(-60.0, -10.0));
    }
    valid.assign(n, 1);
    refresh();
  }
  void refresh() { view = BatchStorage::view(); }
};

// A SAC- or TD3-style config's defaults with 32x32 networks and batches of 16, so an update
// takes microseconds.
template <class Config>
Config small_config() {
  Config c = Config::defaults();
  c.hidden = {32, 32};
  c.batch_size = 16;
  return c;
}

}  // namespace siglab::test
