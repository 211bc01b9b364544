// TwinCritic's action gradient on min(Q_1, Q_2): each critic backpropagates only the columns where
// it is the minimum (padded to Eigen's panels), and the result must be bit for bit the sum of both
// critics' gradients over the whole batch with the other critic's columns weighted 0, which is
// how it was computed before (and how the test computes it here, through QFunction's own calls).
#include "nn_test_util.hpp"

#include <siglab/nn/twin_critic.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

using namespace siglab;

namespace {

// The action gradient the whole-batch way: Q_1's where Q_1 <= Q_2 plus Q_2's elsewhere.
nn::Tensor whole_batch_gradient(nn::TwinCritic& critics, nn::ConstMatMap obs, nn::ConstMatMap act, float weight) {
  const int n = static_cast<int>(obs.cols());
  nn::QWorkspace ws[2];
  const nn::ConstMatMap q1 = critics.critic(0).forward(ws[0], obs, act);
  const nn::ConstMatMap q2 = critics.critic(1).forward(ws[1], obs, act);
  nn::Tensor dq(1, n), sum(static_cast<int>(act.rows()), n);
  for (int j = 0; j < n; ++j) dq.map()(0, j) = weight * (q1(0, j) <= q2(0, j) ? 1.0f : 0.0f);
  sum.map() = critics.critic(0).backward_action(ws[0], dq.cmap());
  for (int j = 0; j < n; ++j) dq.map()(0, j) = weight * (q1(0, j) <= q2(0, j) ? 0.0f : 1.0f);
  sum.map() += critics.critic(1).backward_action(ws[1], dq.cmap());
  return sum;
}

}  // namespace

TEST_CASE("the min-critic action gradient equals the whole batch's through both critics, bit for bit", "[nn][twin_critic]") {
  for (const auto& dims : {std::array<int, 2>{2, 2}, std::array<int, 2>{42, 7}})
    for (const std::vector<int>& hidden : {std::vector<int>{64, 64}, std::vector<int>{256, 256}, std::vector<int>{24}})
      for (int n : {1, 3, 12, 13, 128, 256, 257}) {
        INFO("obs " << dims[0] << " act " << dims[1] << " hidden " << hidden[0] << " x " << hidden.size() << " n " << n);
        sdk::Rng rng(31);
        nn::TwinCritic critics(dims[0], dims[1], hidden, nn::Init::pytorch_default, 3e-4f, rng);
        nn::Tensor obs(dims[0], n), act(dims[1], n);
        test::fill_normal(obs.map(), rng);
        test::fill_normal(act.map(), rng, 0.5);
        const float weight = -1.0f / static_cast<float>(n);
        const nn::Tensor expected = whole_batch_gradient(critics, obs.cmap(), act.cmap(), weight);
        double q_sum = 0;
        const nn::ConstMatMap got = critics.action_grad(obs.cmap(), act.cmap(), weight, nn::TwinCritic::Reduce::min, &q_sum);
        REQUIRE(got.rows() == dims[1]);
        REQUIRE(got.cols() == n);
        int differ = 0;
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < dims[1]; ++i) {
            const float a = expected.cmap()(i, j), b = got(i, j);
            differ += std::memcmp(&a, &b, sizeof a) != 0;  // bits, sign of zero included
          }
        CHECK(differ == 0);
        CHECK(std::isfinite(q_sum));
      }
}
