// SIM learns the dynamics of real tasks: on Navigation and Pendulum transitions (uniform-random
// actions through the env plugins), L_S on held-out transitions falls below l0/10 (l0 = L_ssg at
// the first update, as SII defines it) and below half the error of predicting no motion (s' = s),
// so SIM learned the actions' effect, not just the state's scale. Smaller nets and
// fewer updates than a run uses (64 hidden, 4,000 updates) keep the test short; it still shows it.
#include <catch2/catch.hpp>

#include "plugin_env.hpp"
#include "sig_fakes.hpp"
#include "ssg.hpp"

#include <cmath>
#include <cstdio>

using namespace siglab;

namespace {

struct Transitions {
  std::vector<float> obs, act, rew, next;
  size_t n = 0;
};

Transitions collect(test::PluginEnv& env, size_t count, uint64_t seed) {
  const uint32_t od = env.obs_dim(), ad = env.act_dim();
  sdk::Rng rng(seed);
  Transitions t;
  std::vector<float> o(od), o2(od), a(ad);
  env.reset(rng.next_u64(), o.data());
  uint32_t steps = 0;
  while (t.n < count) {
    for (auto& x : a) x = float(rng.uniform(-1.0, 1.0));
    const siglab_step_result r = env.step(a.data(), o2.data());
    t.obs.insert(t.obs.end(), o.begin(), o.end());
    t.act.insert(t.act.end(), a.begin(), a.end());
    t.rew.push_back(r.reward);
    t.next.insert(t.next.end(), o2.begin(), o2.end());
    ++t.n;
    if (r.terminated || r.truncated || ++steps >= env.horizon()) {
      env.reset(rng.next_u64(), o.data());
      steps = 0;
    } else {
      o = o2;
    }
  }
  return t;
}

// config: complete, as the host passes it after filling the schema's defaults.
void check_sim_learns(const char* library, const char* component, const char* config) {
  test::PluginEnv env(library, component, config);
  const Transitions train = collect(env, 20000, 1), held = collect(env, 2000, 2);
  const int od = int(env.obs_dim()), ad = int(env.act_dim());
  sig::SsgOptions o;
  o.hidden = {64, 64};
  o.sim_lr = o.avm_lr = o.rim_lr = 1e-3f;
  sdk::Rng rng(3);
  sig::Ssg ssg(o, od, ad, rng);
  sdk::Rng pick(4);
  const uint32_t batch = 256;
  std::vector<float> bo(batch * od), ba(batch * ad), br(batch), bn(batch * od), mask(batch, 1.0f);
  double l0 = 0, first_heldout = 0, heldout = 0;
  for (int u = 0; u < 4000; ++u) {
    for (uint32_t i = 0; i < batch; ++i) {
      const size_t k = pick.below(train.n);
      std::copy_n(&train.obs[k * od], od, &bo[i * od]);
      std::copy_n(&train.act[k * ad], ad, &ba[i * ad]);
      std::copy_n(&train.next[k * od], od, &bn[i * od]);
      br[i] = train.rew[k];
    }
    const double l =
        ssg.update(test::batch_of(batch, od, ad, bo.data(), ba.data(), br.data(), bn.data(), mask.data())).l_ssg();
    if (u == 0) {
      l0 = l;
      first_heldout = ssg.evaluate(held.obs.data(), held.act.data(), held.rew.data(), held.next.data(), int(held.n)).l_s;
    }
  }
  heldout = ssg.evaluate(held.obs.data(), held.act.data(), held.rew.data(), held.next.data(), int(held.n)).l_s;
  double still = 0;  // mean ||s' - s||: the error of predicting no motion
  for (size_t k = 0; k < held.n; ++k) {
    double sq = 0;
    for (int i = 0; i < od; ++i) sq += std::pow(double(held.next[k * od + i]) - held.obs[k * od + i], 2);
    still += std::sqrt(sq) / double(held.n);
  }
  std::printf("%s: l0 %.4f; held-out L_S %.5f after the first update, %.5f after 4000; no-motion error %.5f\n",
              component, l0, first_heldout, heldout, still);
  CHECK(heldout < l0 / 10);
  CHECK(heldout < still / 2);
}

}  // namespace

TEST_CASE("SIM learns Navigation's dynamics", "[sig][learn][slow]") {
  check_sim_learns("siglab_navigation.so", "navigation", R"({"horizon": 100, "noise_std": 0.125})");
}

TEST_CASE("SIM learns Pendulum's dynamics", "[sig][learn][slow]") {
  check_sim_learns("siglab_pendulum.so", "pendulum", R"({"g": 10.0, "horizon": 200})");
}
