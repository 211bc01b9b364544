// The tanh-Gaussian head: reparameterised sample and log-prob gradients by central differences,
// the log-prob against the density of tanh(N(m, s^2)) computed numerically, the log_std clamp.
#include "grad_check.hpp"
#include "nn_test_util.hpp"

#include <siglab/nn/tanh_gaussian.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace siglab;

namespace {

struct HeadFixture {
  int A, n;
  nn::Tensor head, eps, wa, wl, d_head;
  nn::TanhGaussian tg;
  HeadFixture(int a, int cols, uint64_t seed) : A(a), n(cols) {
    sdk::Rng rng(seed);
    head.resize(2 * A, n);
    eps.resize(A, n);
    wa.resize(A, n);
    wl.resize(1, n);
    d_head.resize(2 * A, n);
    // Moderate heads: with |u| >~ 4, tanh saturates and a float32 step of a moves by a few ulps,
    // which makes the central difference, not the gradient, meaningless.
    test::fill_normal(head.map(), rng, 0.4);
    test::fill_normal(eps.map(), rng);
    test::fill_normal(wa.map(), rng);
    test::fill_normal(wl.map(), rng);
  }
  double loss(bool with_logp) {
    tg.sample_with(head.cmap(), eps.cmap());
    double l = (tg.action().cast<double>().array() * wa.cmap().cast<double>().array()).sum();
    if (with_logp) l += (tg.log_prob().cast<double>().array() * wl.cmap().cast<double>().array()).sum();
    return l;
  }
  std::vector<float> analytic(bool with_logp) {
    loss(with_logp);
    nn::Tensor zero(1, n);
    zero.map().setZero();
    tg.backward(wa.cmap(), with_logp ? wl.cmap() : zero.cmap(), d_head.map());
    return std::vector<float>(d_head.data(), d_head.data() + d_head.ld() * n);
  }
  std::vector<std::size_t> indices() const {
    std::vector<std::size_t> v;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < 2 * A; ++i) v.push_back(static_cast<std::size_t>(j) * head.ld() + i);
    return v;
  }
};

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

}  // namespace

TEST_CASE("reparameterised sample: d tanh(m + s eps) / d(m, log_std) by central differences", "[nn][tanh_gaussian]") {
  HeadFixture f(3, 6, 1);
  const auto g = f.analytic(false);
  const auto r = test::check_gradient(std::span<float>(f.head.data(), g.size()), g, f.indices(),
                                      [&] { return f.loss(false); }, {1e-3, 1e-2, 1e-3, 1e9});
  INFO(r.first_failure << " worst " << r.worst);
  CHECK(r.ok(0.0));
}

TEST_CASE("log-prob and sample gradients by central differences", "[nn][tanh_gaussian]") {
  HeadFixture f(2, 8, 2);
  const auto g = f.analytic(true);
  const auto r = test::check_gradient(std::span<float>(f.head.data(), g.size()), g, f.indices(),
                                      [&] { return f.loss(true); }, {1e-3, 1e-2, 1e-3, 1e9});
  INFO(r.first_failure << " worst " << r.worst);
  CHECK(r.ok(0.0));
}

TEST_CASE("log_std outside [-20, 2] is clamped and passes no gradient", "[nn][tanh_gaussian]") {
  HeadFixture f(2, 2, 3);
  f.head.map()(2, 0) = 3.5f;   // above the max
  f.head.map()(3, 1) = -25.f;  // below the min
  const auto g = f.analytic(true);
  CHECK(g[2] == 0.0f);
  CHECK(g[f.head.ld() + 3] == 0.0f);
  // The clamped value is used: same log-prob as log_std = 2 exactly.
  f.loss(true);
  const float lp = f.tg.log_prob()(0, 0);
  f.head.map()(2, 0) = 2.0f;
  f.loss(true);
  CHECK(f.tg.log_prob()(0, 0) == Approx(lp).margin(1e-6));
  // And the finite-difference check still passes with the clamp active.
  f.head.map()(2, 0) = 3.5f;
  const auto g2 = f.analytic(true);
  const auto r = test::check_gradient(std::span<float>(f.head.data(), g2.size()), g2, f.indices(),
                                      [&] { return f.loss(true); }, {1e-3, 1e-2, 1e-3, 1e9});
  CHECK(r.ok(0.0));
}

TEST_CASE("log-prob equals the numerical density of tanh(N(m, s^2))", "[nn][tanh_gaussian]") {
  // For one dimension, P(a <= t) = Phi((atanh(t) - m) / s); its central difference is the density.
  const double m = 0.3, ls = -0.4, s = std::exp(ls);
  for (double e : {-2.0, -0.7, 0.0, 0.4, 1.3}) {
    nn::Tensor head(2, 1), eps(1, 1);
    head.map()(0, 0) = static_cast<float>(m);
    head.map()(1, 0) = static_cast<float>(ls);
    eps.map()(0, 0) = static_cast<float>(e);
    nn::TanhGaussian tg;
    tg.sample_with(head.cmap(), eps.cmap());
    const double a = tg.action()(0, 0);
    const double d = 1e-5;
    const double density = (normal_cdf((std::atanh(a + d) - m) / s) - normal_cdf((std::atanh(a - d) - m) / s)) / (2 * d);
    INFO("eps " << e << " a " << a);
    CHECK(std::exp(static_cast<double>(tg.log_prob()(0, 0))) == Approx(density).epsilon(1e-3));
  }
}

TEST_CASE("log-prob of several dimensions sums the per-dimension densities", "[nn][tanh_gaussian]") {
  nn::Tensor head(4, 1), eps(2, 1), h1(2, 1), e1(1, 1);
  head.map() << 0.1f, -0.5f, -1.0f, 0.3f;  // means 0.1, -0.5; log_stds -1, 0.3
  eps.map() << 0.8f, -1.1f;
  nn::TanhGaussian tg, t1;
  tg.sample_with(head.cmap(), eps.cmap());
  double sum = 0.0;
  for (int i = 0; i < 2; ++i) {
    h1.map() << head.cmap()(i, 0), head.cmap()(2 + i, 0);
    e1.map() << eps.cmap()(i, 0);
    t1.sample_with(h1.cmap(), e1.cmap());
    sum += t1.log_prob()(0, 0);
    CHECK(t1.action()(0, 0) == tg.action()(i, 0));
  }
  CHECK(tg.log_prob()(0, 0) == Approx(sum).margin(1e-5));
}

TEST_CASE("samples follow the density exp(log pi): histogram check", "[nn][tanh_gaussian]") {
  const int n = 200000;
  nn::Tensor head(2, n);
  head.map().row(0).setConstant(0.4f);
  head.map().row(1).setConstant(-0.2f);
  sdk::Rng rng(9);
  nn::TanhGaussian tg;
  tg.sample(head.cmap(), rng);
  const int bins = 20;
  std::vector<int> count(bins, 0);
  for (int j = 0; j < n; ++j) {
    const int b = std::min(bins - 1, static_cast<int>((tg.action()(0, j) + 1.0f) / 2.0f * bins));
    ++count[b];
  }
  // Expected mass per bin from the CDF.
  const double m = 0.4, s = std::exp(-0.2);
  for (int b = 1; b < bins - 1; ++b) {
    const double lo = -1.0 + 2.0 * b / bins, hi = lo + 2.0 / bins;
    const double p = normal_cdf((std::atanh(hi) - m) / s) - normal_cdf((std::atanh(lo) - m) / s);
    const double sigma = std::sqrt(n * p * (1 - p));
    INFO("bin " << b);
    CHECK(std::abs(count[b] - n * p) < 5 * sigma + 1);
  }
}

TEST_CASE("deterministic action is tanh(mean)", "[nn][tanh_gaussian]") {
  nn::Tensor head(4, 2), act(2, 2);
  head.map() << 0.5f, -3.0f, 1.0f, 0.0f, 0.1f, 0.1f, 0.2f, 0.2f;
  nn::TanhGaussian::deterministic(head.cmap(), act.map());
  CHECK(act.cmap()(0, 0) == Approx(std::tanh(0.5f)));
  CHECK(act.cmap()(1, 1) == Approx(std::tanh(0.0f)));
  CHECK(act.cmap()(1, 0) == Approx(std::tanh(1.0f)));
}
