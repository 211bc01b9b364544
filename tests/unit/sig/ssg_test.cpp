// SSG losses against a hand computation on a tiny network, and every gradient (SIM, AVM, RIM)
// against central finite differences, including the closed loop: L_A's gradient reaches SIM.
#include <catch2/catch.hpp>

#include "sig_fakes.hpp"
#include "ssg.hpp"

#include <cmath>
#include <vector>

using namespace siglab;
using sig::Ssg;
using sig::SsgOptions;
using Matrix = std::vector<std::vector<float>>;

namespace {

void set_layer(nn::Mlp& net, size_t l, const Matrix& w, const std::vector<float>& b) {
  const nn::Dense& layer = net.layers()[l];
  auto W = layer.weight(net.params().data());
  auto B = layer.bias(net.params().data());
  for (size_t r = 0; r < w.size(); ++r) {
    for (size_t c = 0; c < w[r].size(); ++c) W(long(r), long(c)) = w[r][c];
    B(long(r)) = b[r];
  }
}

// The hand computation: y = W x + b, optionally ReLU.
std::vector<double> affine(const Matrix& w, const std::vector<float>& b, const std::vector<double>& x, bool relu) {
  std::vector<double> y(w.size());
  for (size_t r = 0; r < w.size(); ++r) {
    double s = b[r];
    for (size_t c = 0; c < x.size(); ++c) s += double(w[r][c]) * x[c];
    y[r] = relu ? std::max(0.0, s) : s;
  }
  return y;
}

double norm_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

const Matrix kSimW0{{0.5f, -0.3f, 0.2f}, {0.1f, 0.4f, -0.6f}}, kSimW1{{0.3f, -0.7f}, {0.8f, 0.2f}};
const std::vector<float> kSimB0{0.1f, -0.2f}, kSimB1{0.05f, -0.1f};
const Matrix kAvmW0{{0.2f, -0.1f, 0.4f, 0.3f}, {-0.5f, 0.6f, 0.1f, -0.2f}}, kAvmW1{{0.9f, -0.4f}};
const std::vector<float> kAvmB0{0.0f, 0.1f}, kAvmB1{0.05f};
const Matrix kRimW0{{0.7f, -0.2f}, {0.3f, 0.5f}}, kRimW1{{-1.2f, 0.6f}};
const std::vector<float> kRimB0{-0.1f, 0.2f}, kRimB1{0.3f};

// Two transitions, obs 2, act 1.
const std::vector<float> kObs{0.3f, -0.5f, -0.2f, 0.8f}, kAct{0.4f, -0.7f}, kRew{-1.0f, 0.0f},
    kNext{0.35f, -0.45f, -0.3f, 0.75f};

Ssg tiny(bool use_avm) {
  SsgOptions o;
  o.hidden = {2};
  o.use_avm = use_avm;
  sdk::Rng rng(1);
  Ssg ssg(o, 2, 1, rng);
  set_layer(ssg.sim(), 0, kSimW0, kSimB0);
  set_layer(ssg.sim(), 1, kSimW1, kSimB1);
  set_layer(ssg.avm(), 0, kAvmW0, kAvmB0);
  set_layer(ssg.avm(), 1, kAvmW1, kAvmB1);
  set_layer(ssg.rim(), 0, kRimW0, kRimB0);
  set_layer(ssg.rim(), 1, kRimW1, kRimB1);
  return ssg;
}

}  // namespace

TEST_CASE("SSG losses equal a hand computation on a tiny network", "[sig][ssg]") {
  // No data observed yet: the standardiser is the identity (mean 0, scale 1).
  double l_s = 0, l_a = 0, l_r = 0;
  for (int j = 0; j < 2; ++j) {
    const std::vector<double> s{kObs[2 * j], kObs[2 * j + 1]}, s2{kNext[2 * j], kNext[2 * j + 1]};
    const std::vector<double> x{s[0], s[1], kAct[j]};
    const auto delta = affine(kSimW1, kSimB1, affine(kSimW0, kSimB0, x, true), false);
    const std::vector<double> f{s[0] + delta[0], s[1] + delta[1]};  // residual form
    l_s += norm_diff(s2, f);
    const auto g = affine(kAvmW1, kAvmB1, affine(kAvmW0, kAvmB0, {s[0], s[1], f[0], f[1]}, true), false);
    l_a += std::abs(kAct[j] - std::tanh(g[0]));
    const auto h = affine(kRimW1, kRimB1, affine(kRimW0, kRimB0, s2, true), false);
    l_r += std::abs(kRew[j] - h[0]);
  }
  l_s /= 2, l_a /= 2, l_r /= 2;

  Ssg ssg = tiny(true);
  const sig::SsgLosses L = ssg.losses(kObs.data(), kAct.data(), kRew.data(), kNext.data(), 2);
  CHECK(L.l_s == Approx(l_s).epsilon(1e-5));
  CHECK(L.l_a == Approx(l_a).epsilon(1e-5));
  CHECK(L.l_r == Approx(l_r).epsilon(1e-5));
  CHECK(L.l_sa() == Approx(l_s + l_a).epsilon(1e-5));
  CHECK(L.l_ssg() == Approx(l_s + l_a + l_r).epsilon(1e-5));

  // Without AVM: L_SA = L_S, the other two unchanged.
  Ssg plain = tiny(false);
  const sig::SsgLosses P = plain.losses(kObs.data(), kAct.data(), kRew.data(), kNext.data(), 2);
  CHECK(P.l_a == 0.0);
  CHECK(P.l_sa() == Approx(l_s).epsilon(1e-5));
  CHECK(P.l_ssg() == Approx(l_s + l_r).epsilon(1e-5));
}

namespace {

struct Data {
  std::vector<float> obs, act, rew, next;
  int n;
};

Data make_data(int n, int obs_dim, int act_dim, uint64_t seed) {
  sdk::Rng rng(seed);
  Data d{{}, {}, {}, {}, n};
  for (int i = 0; i < n * obs_dim; ++i) d.obs.push_back(float(rng.normal(0.5, 2.0)));
  for (int i = 0; i < n * act_dim; ++i) d.act.push_back(float(rng.uniform(-0.9, 0.9)));
  for (int i = 0; i < n; ++i) d.rew.push_back(rng.uniform() < 0.5 ? -1.0f : 0.0f);
  for (int i = 0; i < n * obs_dim; ++i) d.next.push_back(d.obs[i] + float(rng.normal(0.0, 0.3)));
  return d;
}

Ssg random_ssg(bool use_avm, const Data& d, int obs_dim, int act_dim, float lr = 3e-4f) {
  SsgOptions o;
  o.hidden = {6, 5};
  o.sim_lr = o.avm_lr = o.rim_lr = lr;
  o.use_avm = use_avm;
  sdk::Rng rng(7);
  Ssg ssg(o, obs_dim, act_dim, rng);
  // Non-trivial standardisation, so the 1/scale factor on AVM's input gradient is exercised.
  ssg.obs_norm().observe(d.obs.data(), d.n);
  ssg.act_norm().observe(d.act.data(), d.n);
  std::vector<float> deltas(d.next.size());
  for (size_t i = 0; i < deltas.size(); ++i) deltas[i] = d.next[i] - d.obs[i];
  ssg.delta_norm().observe(deltas.data(), d.n);
  return ssg;
}

enum class Which { s, a, r };

double loss_of(Ssg& ssg, const Data& d, Which w) {
  const sig::SsgLosses L = ssg.evaluate(d.obs.data(), d.act.data(), d.rew.data(), d.next.data(), d.n);
  return w == Which::s ? L.l_s : (w == Which::a ? L.l_a : L.l_r);
}

// Central differences of one loss with respect to every parameter of net, against `analytic`.
void check_gradient(Ssg& ssg, nn::Mlp& net, const Data& d, Which w, const std::vector<float>& analytic) {
  auto p = net.params();
  const float h = 2e-3f;
  double max_abs = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const float keep = p[i];
    p[i] = keep + h;
    const double up = loss_of(ssg, d, w);
    p[i] = keep - h;
    const double down = loss_of(ssg, d, w);
    p[i] = keep;
    const double fd = (up - down) / (2.0 * h);
    max_abs = std::max(max_abs, std::abs(fd));
    INFO("parameter " << i);
    CHECK(analytic[i] == Approx(fd).margin(2e-3).epsilon(2e-2));
  }
  CHECK(max_abs > 1e-3);  // the loss does depend on these parameters
}

std::vector<float> grads(nn::Mlp& net) { return {net.grads().begin(), net.grads().end()}; }

}  // namespace

TEST_CASE("SSG gradients match finite differences, and L_A's gradient reaches SIM", "[sig][ssg][gradient]") {
  const int obs_dim = 3, act_dim = 2;
  const Data d = make_data(8, obs_dim, act_dim, 11);
  Ssg with = random_ssg(true, d, obs_dim, act_dim);
  Ssg without = random_ssg(false, d, obs_dim, act_dim);
  with.losses(d.obs.data(), d.act.data(), d.rew.data(), d.next.data(), d.n);
  without.losses(d.obs.data(), d.act.data(), d.rew.data(), d.next.data(), d.n);
  const std::vector<float> sim_with = grads(with.sim()), sim_without = grads(without.sim());
  REQUIRE(with.sim().params().size() == without.sim().params().size());
  for (size_t i = 0; i < sim_with.size(); ++i) REQUIRE(with.sim().params()[i] == without.sim().params()[i]);

  SECTION("SIM without AVM: dL_S") { check_gradient(without, without.sim(), d, Which::s, sim_without); }
  SECTION("SIM with AVM: the difference is dL_A/d(SIM), the closed loop") {
    std::vector<float> loop(sim_with.size());
    for (size_t i = 0; i < loop.size(); ++i) loop[i] = sim_with[i] - sim_without[i];
    check_gradient(with, with.sim(), d, Which::a, loop);
  }
  SECTION("AVM: dL_A") { check_gradient(with, with.avm(), d, Which::a, grads(with.avm())); }
  SECTION("RIM: dL_R") { check_gradient(with, with.rim(), d, Which::r, grads(with.rim())); }
}

TEST_CASE("an SSG update lowers the loss on its batch and the state round-trips", "[sig][ssg]") {
  const Data d = make_data(64, 3, 2, 5);
  Ssg ssg = random_ssg(true, d, 3, 2, 1e-2f);
  const siglab_batch b =
      test::batch_of(uint32_t(d.n), 3, 2, d.obs.data(), d.act.data(), d.rew.data(), d.next.data(), nullptr);
  const double first = ssg.update(b).l_ssg();
  for (int i = 0; i < 200; ++i) ssg.update(b);
  CHECK(ssg.evaluate(d.obs.data(), d.act.data(), d.rew.data(), d.next.data(), d.n).l_ssg() < 0.8 * first);

  nn::ByteWriter w;
  ssg.save(w);
  const auto bytes = w.take();
  Ssg copy = random_ssg(true, make_data(64, 3, 2, 99), 3, 2, 1e-2f);
  nn::ByteReader r(bytes);
  copy.load(r);
  CHECK(r.done());
  const double a = ssg.evaluate(d.obs.data(), d.act.data(), d.rew.data(), d.next.data(), d.n).l_ssg();
  const double c = copy.evaluate(d.obs.data(), d.act.data(), d.rew.data(), d.next.data(), d.n).l_ssg();
  CHECK(a == c);
}
