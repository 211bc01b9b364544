// QFunction: the concatenated input, parameter gradients and the action gradient.
#include "grad_check.hpp"
#include "nn_test_util.hpp"

#include <siglab/nn/q_function.hpp>

#include <catch2/catch.hpp>

using namespace siglab;

TEST_CASE("QFunction action gradient matches central differences, params untouched", "[nn][q_function]") {
  sdk::Rng rng(4);
  nn::QFunction q(3, 2, {24, 24});
  q.net().init(nn::Init::pytorch_default, rng);
  nn::Tensor obs(3, 5), act(2, 5), w(1, 5);
  test::fill_normal(obs.map(), rng);
  test::fill_normal(act.map(), rng, 0.5);
  test::fill_normal(w.map(), rng);
  nn::QWorkspace ws;
  auto loss = [&] {
    const nn::ConstMatMap v = q.forward(ws, obs.cmap(), act.cmap());
    return (v.cast<double>().array() * w.cmap().cast<double>().array()).sum();
  };
  loss();
  for (float& g : q.net().grads()) g = 3.0f;
  const nn::ConstMatMap da = q.backward_action(ws, w.cmap());
  for (float g : q.net().grads()) REQUIRE(g == 3.0f);  // no weight gradients formed
  std::vector<float> analytic(act.ld() * 5, 0.0f);
  std::vector<std::size_t> idx;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 2; ++i) {
      analytic[j * act.ld() + i] = da(i, j);
      idx.push_back(j * act.ld() + i);
    }
  const auto r = test::check_gradient(std::span<float>(act.data(), analytic.size()), analytic, idx, loss, {1e-3});
  INFO(r.first_failure);
  CHECK(r.ok());

  loss();
  q.backward_params(ws, w.cmap(), nn::GradMode::overwrite);
  const std::vector<float> gp(q.net().grads().begin(), q.net().grads().end());
  const auto rp = test::check_gradient(q.net().params(), gp, test::mlp_param_indices(q.net()), loss, {1e-3});
  INFO(rp.first_failure << " failed " << rp.failed << " checked " << rp.checked << " skipped " << rp.skipped);
  CHECK(rp.ok());
}
