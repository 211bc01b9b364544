// The critic gradient check every actor-critic test runs: both critics' weight gradients from
// critic_loss against central differences of that loss, on the target compute_target gives.
#pragma once

#include "grad_check.hpp"
#include "nn_test_util.hpp"

#include <siglab/abi/batch.h>

#include <catch2/catch.hpp>

#include <vector>

namespace siglab::test {

// A: SAC, TD3 or an algorithm built on them (anything with compute_target, critic_loss, critic(i)).
template <class A>
void check_critic_gradients(A& algo, const siglab_batch& b) {
  algo.compute_target(b);
  for (int i = 0; i < 2; ++i) {
    algo.critic_loss(b);
    nn::Mlp& net = algo.critic(i).net();
    const std::vector<float> g(net.grads().begin(), net.grads().end());
    const auto r = check_gradient(net.params(), g, mlp_param_indices(net), [&] { return algo.critic_loss(b).loss; },
                                  {1e-3});
    INFO("critic " << i << ": checked " << r.checked << " skipped " << r.skipped << " " << r.first_failure);
    CHECK(r.ok());
  }
}

}  // namespace siglab::test
