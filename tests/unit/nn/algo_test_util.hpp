// A synthetic replay batch for the SAC/TD3 tests: random transitions with the ABI's layout.
#pragma once

#include <siglab/abi/batch.h>
#include <siglab/sdk/random.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace siglab::test {

struct FakeBatch {
  std::vector<float> obs, act, reward, next_obs, mask, mc_return;
  std::vector<uint8_t> is_demo, is_imagined, valid;
  siglab_batch view{};

  FakeBatch(uint32_t n, uint32_t obs_dim, uint32_t act_dim, uint64_t seed) {
    sdk::Rng rng(seed);
    auto fill = [&](std::vector<float>& v, std::size_t size, double lo, double hi) {
      v.resize(size);
      for (float& x : v) x = static_cast<float>(rng.uniform(lo, hi));
    };
    fill(obs, std::size_t{n} * obs_dim, -1.0, 1.0);
    fill(act, std::size_t{n} * act_dim, -1.0, 1.0);
    fill(reward, n, -1.0, 0.0);
    fill(next_obs, std::size_t{n} * obs_dim, -1.0, 1.0);
    mask.assign(n, 1.0f);
    mc_return.resize(n);
    for (uint32_t i = 0; i < n; ++i) {
      if (i % 7 == 3) mask[i] = 0.0f;  // a few true terminals
      // Known returns on most rows, NaN (imagined / unfinished) on some, a few large ones.
      mc_return[i] = i % 5 == 1 ? std::numeric_limits<float>::quiet_NaN()
                                : static_cast<float>(i % 3 == 0 ? 50.0 : rng.uniform(-60.0, -10.0));
    }
    is_demo.assign(n, 0);
    is_imagined.assign(n, 0);
    valid.assign(n, 1);
    view.struct_size = sizeof(view);
    view.n = n;
    view.seq_len = 1;
    view.obs_dim = obs_dim;
    view.act_dim = act_dim;
    refresh();
  }
  void refresh() {
    view.obs = obs.data();
    view.act = act.data();
    view.reward = reward.data();
    view.next_obs = next_obs.data();
    view.mask = mask.data();
    view.mc_return = mc_return.data();
    view.is_demo = is_demo.data();
    view.is_imagined = is_imagined.data();
    view.valid = valid.data();
  }
};

}  // namespace siglab::test
