// MBPO's probabilistic ensemble: the gradient of its whole objective (Gaussian NLL through the
// soft log-variance bounds, the bound penalty, per-layer weight decay) by central differences, and
// a fit that recovers a known noise variance.
#include "grad_check.hpp"
#include "nn_test_util.hpp"

#include "gaussian_ensemble.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace siglab;

namespace {

mbpo::EnsembleOptions small_options() {
  mbpo::EnsembleOptions o;
  o.in = 4;
  o.out = 3;
  o.hidden = {9, 7};
  o.members = 3;
  o.weight_decay = {0.05f, 0.1f, 0.2f};  // large, so the decay term shows in the check
  o.lr = 1e-3f;
  o.bound_penalty = 0.3f;
  o.max_logvar_init = 0.2f;
  o.min_logvar_init = -1.5f;  // near the outputs' range, so both soft bounds bend the gradient
  return o;
}

struct Batches {
  std::vector<std::vector<float>> x, y;
  std::vector<nn::ConstMatMap> xs, ys;
  Batches(const mbpo::EnsembleOptions& o, int rows, sdk::Rng& rng) {
    for (int m = 0; m < o.members; ++m) {
      x.emplace_back(size_t(rows * o.in));
      y.emplace_back(size_t(rows * o.out));
      for (auto& v : x.back()) v = float(rng.normal());
      for (auto& v : y.back()) v = float(1.5 * rng.normal());
    }
    for (int m = 0; m < o.members; ++m) {
      xs.push_back(nn::batch_view(x[size_t(m)].data(), o.in, rows));
      ys.push_back(nn::batch_view(y[size_t(m)].data(), o.out, rows));
    }
  }
};

}  // namespace

TEST_CASE("ensemble objective: member and bound gradients match central differences", "[mbpo][ensemble]") {
  sdk::Rng rng(11);
  const auto o = small_options();
  mbpo::GaussianEnsemble ens(o, rng);
  // Spread the raw log-variance outputs over both bounds' bends.
  for (int m = 0; m < o.members; ++m)
    for (auto& p : ens.net(m).params()) p *= 2.0f;
  Batches b(o, 6, rng);
  auto loss = [&] { return ens.objective(b.xs, b.ys); };
  loss();
  test::GradCheck opt;
  opt.h = 3e-3;
  for (int m : {0, 2}) {
    loss();
    const std::vector<float> g(ens.net(m).grads().begin(), ens.net(m).grads().end());
    const auto r = test::check_gradient(ens.net(m).params(), g, test::mlp_param_indices(ens.net(m)), loss, opt);
    INFO("member " << m << ": checked " << r.checked << " skipped " << r.skipped << " worst " << r.worst << " "
                   << r.first_failure);
    CHECK(r.ok());
  }
  loss();
  const std::vector<float> gb(ens.bound_grads().begin(), ens.bound_grads().end());
  std::vector<size_t> all(gb.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  const auto r = test::check_gradient(ens.bounds(), gb, all, loss, opt);
  INFO("bounds: checked " << r.checked << " worst " << r.worst << " " << r.first_failure);
  CHECK(r.ok(0.0));
}

TEST_CASE("ensemble: every log-variance lies inside the soft bounds", "[mbpo][ensemble]") {
  sdk::Rng rng(5);
  // Official bounds, far apart. (Soft bounds are soft: with close ones, min + softplus(max - min)
  // lies above max; at -10 and 0.5 the excess is 3e-5.)
  auto o = small_options();
  o.max_logvar_init = 0.5f;
  o.min_logvar_init = -10.0f;
  mbpo::GaussianEnsemble ens(o, rng);
  for (auto& p : ens.net(1).params()) p *= 30.0f;  // raw outputs far past both bounds
  Batches b(o, 50, rng);
  nn::Tensor mean(o.out, 50), lv(o.out, 50);
  ens.predict(1, b.xs[0], mean.map(), lv.map());
  for (int j = 0; j < 50; ++j)
    for (int d = 0; d < o.out; ++d) {
      CHECK(lv.map()(d, j) <= o.max_logvar_init + 1e-4f);
      CHECK(lv.map()(d, j) >= o.min_logvar_init - 1e-5f);
    }
}

TEST_CASE("ensemble training: the means fit y = A x and the variances the noise (std 0.3)", "[mbpo][ensemble]") {
  sdk::Rng rng(3);
  mbpo::EnsembleOptions o;
  o.in = 2;
  o.out = 2;
  o.hidden = {32, 32};
  o.members = 2;
  o.weight_decay = {0.0f, 0.0f, 0.0f};
  o.lr = 3e-3f;
  mbpo::GaussianEnsemble ens(o, rng);
  const int n = 256;
  std::vector<float> x(size_t(n * 2)), y(size_t(n * 2));
  std::vector<nn::ConstMatMap> xs, ys;
  for (int m = 0; m < 2; ++m) {
    xs.push_back(nn::batch_view(x.data(), 2, n));
    ys.push_back(nn::batch_view(y.data(), 2, n));
  }
  for (int step = 0; step < 3000; ++step) {
    for (int i = 0; i < n; ++i) {
      const float a = float(rng.uniform(-1, 1)), c = float(rng.uniform(-1, 1));
      x[size_t(2 * i)] = a;
      x[size_t(2 * i + 1)] = c;
      y[size_t(2 * i)] = 0.8f * a - 0.5f * c + float(0.3 * rng.normal());
      y[size_t(2 * i + 1)] = 0.2f * a + float(0.3 * rng.normal());
    }
    ens.train_step(xs, ys);
  }
  nn::Tensor mean(2, n), lv(2, n);
  ens.predict(0, xs[0], mean.map(), lv.map());
  double err = 0.0, var = 0.0;
  for (int i = 0; i < n; ++i) {
    const double a = x[size_t(2 * i)], c = x[size_t(2 * i + 1)];
    err += std::pow(mean.map()(0, i) - (0.8 * a - 0.5 * c), 2) + std::pow(mean.map()(1, i) - 0.2 * a, 2);
    var += std::exp(double(lv.map()(0, i))) + std::exp(double(lv.map()(1, i)));
  }
  CHECK(std::sqrt(err / (2 * n)) < 0.06);     // the means: close to the noiseless map
  CHECK(var / (2 * n) == Approx(0.09).epsilon(0.25));  // the variance: 0.3^2 within 25%
}
