// Finite-difference checks of Dense/Mlp parameter and input gradients, workspace reuse, init.
#include "grad_check.hpp"
#include "nn_test_util.hpp"

#include <siglab/nn/mlp.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

using namespace siglab;
using nn::Activation;

namespace {

struct Fixture {
  nn::Mlp net;
  nn::MlpWorkspace ws;
  nn::Tensor x, w, dx;
  sdk::Rng rng{42};

  Fixture(nn::MlpSpec spec, int n) : net(spec) {
    net.init(nn::Init::pytorch_default, rng);
    x.resize(spec.in, n);
    w.resize(spec.out, n);
    dx.resize(spec.in, n);
    test::fill_normal(x.map(), rng);
    test::fill_normal(w.map(), rng);
  }
  // L = sum(w .* net(x)), in double.
  double loss() {
    const nn::ConstMatMap y = net.forward(ws, x.cmap());
    return (y.cast<double>().array() * w.cmap().cast<double>().array()).sum();
  }
  void backward() {
    loss();
    nn::MatMap d = dx.map();
    net.backward(ws, w.cmap(), nn::GradMode::overwrite, &d);
  }
};

// ReLU networks use a small step so few entries sit within h of a kink.
void check_all(Fixture& f, std::size_t stride = 1, test::GradCheck opt = {}) {
  f.backward();
  const std::vector<float> gp(f.net.grads().begin(), f.net.grads().end());
  const auto pr = test::check_gradient(f.net.params(), gp, test::every(test::mlp_param_indices(f.net), stride),
                                       [&] { return f.loss(); }, opt);
  INFO("params: checked " << pr.checked << " skipped " << pr.skipped << " worst " << pr.worst << " "
                          << pr.first_failure);
  CHECK(pr.ok());
  const std::vector<float> gx(f.dx.data(), f.dx.data() + f.dx.ld() * f.dx.cols());
  std::vector<std::size_t> xi;
  for (int j = 0; j < f.x.cols(); ++j)
    for (int i = 0; i < f.x.rows(); ++i) xi.push_back(static_cast<std::size_t>(j) * f.x.ld() + i);
  const auto xr = test::check_gradient(std::span<float>(f.x.data(), gx.size()), gx, xi, [&] { return f.loss(); }, opt);
  INFO("inputs: checked " << xr.checked << " skipped " << xr.skipped << " worst " << xr.worst << " "
                          << xr.first_failure);
  CHECK(xr.ok());
}

}  // namespace

TEST_CASE("Mlp tanh: parameter and input gradients match central differences", "[nn][mlp]") {
  Fixture f(nn::MlpSpec{3, {20, 17}, 2, Activation::tanh, Activation::identity}, 5);
  check_all(f);
}

TEST_CASE("Mlp SiLU (MBPO's swish): parameter and input gradients match central differences", "[nn][mlp]") {
  Fixture f(nn::MlpSpec{5, {12, 9, 7}, 4, Activation::silu, Activation::identity}, 6);
  check_all(f);
}

TEST_CASE("SiLU's forward is x sigmoid(x), Dense alone computes it, its derivative needs the pre-activation", "[nn][mlp]") {
  nn::Tensor y(3, 1);
  const float xs[3] = {-2.0f, 0.0f, 1.5f};
  for (int i = 0; i < 3; ++i) y.map()(i, 0) = xs[i];
  nn::silu_in_place(y.map());
  for (int i = 0; i < 3; ++i) CHECK(y.map()(i, 0) == Approx(xs[i] / (1.0 + std::exp(-double(xs[i])))).epsilon(1e-6));
  nn::Tensor g(3, 1);
  CHECK_THROWS_AS(nn::times_derivative(g.map(), y.cmap(), Activation::silu), std::logic_error);
  CHECK(nn::activation_from_string("silu") == Activation::silu);
}

TEST_CASE("Mlp ReLU with tanh output: gradients match central differences", "[nn][mlp]") {
  Fixture f(nn::MlpSpec{4, {16, 12}, 3, Activation::relu, Activation::tanh}, 6);
  check_all(f, 1, {1e-3});
}

TEST_CASE("Mlp with padded widths (ld != rows): gradients match", "[nn][mlp]") {
  // 64 rows -> ld 80, 40 -> 48: exercises the padded layouts the 256-wide networks use.
  Fixture f(nn::MlpSpec{7, {64, 40}, 1, Activation::relu, Activation::identity}, 9);
  check_all(f, 7, {1e-3});
}

TEST_CASE("gradient check catches a wrong gradient", "[nn][mlp]") {
  Fixture f(nn::MlpSpec{3, {8}, 2, Activation::tanh, Activation::identity}, 4);
  f.backward();
  std::vector<float> g(f.net.grads().begin(), f.net.grads().end());
  for (float& v : g) v *= 1.05f;  // a 5% error, e.g. a wrong mean normalisation
  const auto r = test::check_gradient(f.net.params(), g, test::mlp_param_indices(f.net), [&] { return f.loss(); });
  CHECK_FALSE(r.ok());
}

TEST_CASE("Mlp accumulate adds to existing gradients, none leaves them", "[nn][mlp]") {
  Fixture f(nn::MlpSpec{3, {8, 8}, 2, Activation::relu, Activation::identity}, 4);
  f.backward();
  const std::vector<float> g1(f.net.grads().begin(), f.net.grads().end());
  f.loss();
  f.net.backward(f.ws, f.w.cmap(), nn::GradMode::accumulate, nullptr);
  for (std::size_t i = 0; i < g1.size(); ++i) REQUIRE(f.net.grads()[i] == Approx(2 * g1[i]).margin(1e-6));
  f.loss();
  f.net.backward(f.ws, f.w.cmap(), nn::GradMode::none, nullptr);
  for (std::size_t i = 0; i < g1.size(); ++i) REQUIRE(f.net.grads()[i] == Approx(2 * g1[i]).margin(1e-6));
}

TEST_CASE("Mlp forward equals a plain per-sample computation", "[nn][mlp]") {
  sdk::Rng rng(3);
  nn::Mlp net(nn::MlpSpec{5, {24}, 3, Activation::relu, Activation::identity});
  net.init(nn::Init::pytorch_default, rng);
  nn::Tensor x(5, 7);
  test::fill_normal(x.map(), rng);
  nn::MlpWorkspace ws;
  const nn::ConstMatMap y = net.forward(ws, x.cmap());
  const auto& l0 = net.layers()[0];
  const auto& l1 = net.layers()[1];
  const float* p = net.params().data();
  for (int s = 0; s < 7; ++s) {
    Eigen::VectorXf h(24);
    for (int i = 0; i < 24; ++i) {
      double z = l0.bias(p)(i);
      for (int j = 0; j < 5; ++j) z += static_cast<double>(l0.weight(p)(i, j)) * x.cmap()(j, s);
      h(i) = static_cast<float>(std::max(z, 0.0));
    }
    for (int i = 0; i < 3; ++i) {
      double z = l1.bias(p)(i);
      for (int j = 0; j < 24; ++j) z += static_cast<double>(l1.weight(p)(i, j)) * h(j);
      REQUIRE(y(i, s) == Approx(z).margin(1e-5));
    }
  }
}

TEST_CASE("workspaces are reused: no reallocation for the same or a smaller batch", "[nn][mlp]") {
  sdk::Rng rng(5);
  nn::Mlp net(nn::MlpSpec{3, {256, 256}, 1, Activation::relu, Activation::identity});
  net.init(nn::Init::pytorch_default, rng);
  nn::Tensor x(3, 256);
  nn::MlpWorkspace ws;
  net.forward(ws, x.cmap());
  const float* before = ws.out[1].data();
  net.forward(ws, x.cmap());
  nn::Tensor x1(3, 1);
  net.forward(ws, x1.cmap());
  net.forward(ws, x.cmap());
  CHECK(ws.out[1].data() == before);
  CHECK(ws.out[1].ld() == 272);  // padded_ld(256)
}

TEST_CASE("padded_ld avoids 64-float multiples", "[nn][matrix]") {
  CHECK(nn::padded_ld(1) == 1);
  CHECK(nn::padded_ld(8) == 8);
  CHECK(nn::padded_ld(9) == 16);
  CHECK(nn::padded_ld(64) == 80);
  CHECK(nn::padded_ld(256) == 272);
  CHECK(nn::padded_ld(257) == 272);
  CHECK(nn::padded_ld(100) == 112);
}

TEST_CASE("initialisers: PyTorch default and Xavier bounds and spread", "[nn][init]") {
  sdk::Rng rng(11);
  nn::Mlp net(nn::MlpSpec{64, {256}, 8, Activation::relu, Activation::identity});
  net.init(nn::Init::pytorch_default, rng);
  const auto& l0 = net.layers()[0];
  const float* p = net.params().data();
  const double bound = 1.0 / 8.0;  // 1/sqrt(64)
  double sum2 = 0.0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 256; ++i) {
      const double w = l0.weight(p)(i, j);
      REQUIRE(std::abs(w) <= bound);
      sum2 += w * w;
    }
  CHECK(sum2 / (64 * 256) == Approx(bound * bound / 3).epsilon(0.05));  // Var U(-b,b) = b^2/3
  for (int i = 0; i < 256; ++i) REQUIRE(std::abs(l0.bias(p)(i)) <= bound);
  CHECK(l0.bias(p).cwiseAbs().maxCoeff() > 0.0f);
  // Padding stays zero.
  for (int j = 0; j < 64; ++j)
    for (int i = 256; i < l0.ld; ++i) REQUIRE(p[l0.w_off + static_cast<std::size_t>(j) * l0.ld + i] == 0.0f);

  net.init(nn::Init::xavier_uniform, rng);
  const double xb = std::sqrt(6.0 / (64 + 256));
  sum2 = 0.0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 256; ++i) {
      const double w = l0.weight(p)(i, j);
      REQUIRE(std::abs(w) <= xb);
      sum2 += w * w;
    }
  CHECK(sum2 / (64 * 256) == Approx(xb * xb / 3).epsilon(0.05));
  CHECK(l0.bias(p).cwiseAbs().maxCoeff() == 0.0f);
}

TEST_CASE("initialisation is deterministic given the seed", "[nn][init]") {
  const nn::MlpSpec spec{3, {32, 32}, 2, Activation::relu, Activation::identity};
  nn::Mlp a(spec), b(spec), c(spec);
  sdk::Rng ra(7), rb(7), rc(8);
  a.init(nn::Init::pytorch_default, ra);
  b.init(nn::Init::pytorch_default, rb);
  c.init(nn::Init::pytorch_default, rc);
  CHECK(std::equal(a.params().begin(), a.params().end(), b.params().begin()));
  CHECK_FALSE(std::equal(a.params().begin(), a.params().end(), c.params().begin()));
  CHECK(a.parameter_count() == (3 * 32 + 32) + (32 * 32 + 32) + (32 * 2 + 2));
}
