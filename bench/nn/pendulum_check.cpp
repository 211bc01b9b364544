// A learning check of SAC and TD3 on Pendulum that needs no trainer: loads the pendulum plugin
// through its C ABI, keeps a plain replay buffer, and runs the spec's loop (uniform-random warm-up
// steps, then one update per step, evaluation every 1000 steps with 5 deterministic episodes on a
// separate env instance). The trainer in core/run is the real thing; this is the algorithm-side
// check that the updates learn at all.
//
//   siglab_pendulum_check sac|td3 [seeds=3] [steps=15000] [warmup=1000]
#include "sac.hpp"
#include "td3.hpp"

#include <siglab/abi/plugin.h>
#include <siglab/sdk/random.hpp>

#include <dlfcn.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

using namespace siglab;

namespace {

struct Env {
  const siglab_env_api* api = nullptr;
  siglab_instance* inst = nullptr;
  float low = -1, high = 1;
  ~Env() {
    if (inst) api->destroy(inst);
  }
  void reset(uint64_t seed, float* obs) { api->reset(inst, seed, obs, 3); }
  siglab_step_result step(float a, float* next) {
    const float u = low + (a + 1.0f) * 0.5f * (high - low);  // [-1,1] -> env units
    siglab_step_result r{};
    r.struct_size = sizeof r;
    if (api->step(inst, &u, 1, next, 3, &r) != SIGLAB_OK) throw std::runtime_error(api->last_error(inst));
    return r;
  }
};

std::unique_ptr<Env> make_env(const siglab_component* c) {
  auto e = std::make_unique<Env>();
  e->api = static_cast<const siglab_env_api*>(c->api);
  siglab_host host{};
  host.struct_size = sizeof host;
  host.abi_version = SIGLAB_ABI_VERSION;
  char err[256] = {};
  siglab_create_args a{};
  a.struct_size = sizeof a;
  a.abi_version = SIGLAB_ABI_VERSION;
  a.host = &host;
  a.config_json = R"({"g": 10.0, "horizon": 200})";
  a.error = err;
  a.error_capacity = sizeof err;
  if (e->api->create(&a, &e->inst) != SIGLAB_OK) throw std::runtime_error(err);
  siglab_env_spec spec{};
  spec.struct_size = sizeof spec;
  e->api->get_spec(e->inst, &spec);
  e->low = spec.act_low[0];
  e->high = spec.act_high[0];
  return e;
}

struct Replay {
  std::vector<float> obs, act, rew, next, mask, mc, sobs, sact, srew, snext, smask, smc;
  std::vector<uint8_t> flags;
  void add(const float* o, float a, float r, const float* n, float m) {
    obs.insert(obs.end(), o, o + 3);
    act.push_back(a);
    rew.push_back(r);
    next.insert(next.end(), n, n + 3);
    mask.push_back(m);
  }
  std::size_t size() const { return rew.size(); }
  siglab_batch sample(uint32_t n, sdk::Rng& rng) {
    sobs.resize(n * 3);
    snext.resize(n * 3);
    sact.resize(n);
    srew.resize(n);
    smask.resize(n);
    smc.assign(n, std::nanf(""));
    flags.assign(n, 0);
    for (uint32_t i = 0; i < n; ++i) {
      const std::size_t k = rng.below(size());
      for (int d = 0; d < 3; ++d) {
        sobs[i * 3 + d] = obs[k * 3 + d];
        snext[i * 3 + d] = next[k * 3 + d];
      }
      sact[i] = act[k];
      srew[i] = rew[k];
      smask[i] = mask[k];
    }
    return siglab_batch{sizeof(siglab_batch), n, 1, 3, 1, sobs.data(), sact.data(), srew.data(), snext.data(),
                        smask.data(), smc.data(), flags.data(), flags.data(), flags.data()};
  }
};

template <class Algo>
double evaluate(Algo& algo, Env& env, uint64_t seed) {
  double total = 0;
  for (int ep = 0; ep < 5; ++ep) {
    float o[3], n[3], a;
    env.reset(seed * 1000 + ep, o);
    for (;;) {
      algo.act(o, 1, true, &a);
      const auto r = env.step(a, n);
      total += r.reward;
      std::copy(n, n + 3, o);
      if (r.terminated || r.truncated) break;
    }
  }
  return total / 5;
}

template <class Algo>
double run(Algo& algo, const siglab_component* c, uint64_t seed, int steps, int warmup) {
  auto env = make_env(c), eval_env = make_env(c);
  Replay buf;
  sdk::Rng rng(seed * 7919 + 1);
  float o[3], n[3], a;
  uint64_t episode = 0;
  env->reset(seed * 100000 + episode, o);
  double best = -1e9, last = -1e9;
  for (int t = 1; t <= steps; ++t) {
    if (t <= warmup) a = static_cast<float>(rng.uniform(-1, 1));
    else algo.act(o, 1, false, &a);
    const auto r = env->step(a, n);
    buf.add(o, a, r.reward, n, r.terminated ? 0.0f : 1.0f);
    std::copy(n, n + 3, o);
    if (r.terminated || r.truncated) env->reset(seed * 100000 + ++episode, o);
    if (t > warmup) {
      const siglab_batch b = buf.sample(256, rng);
      algo.update(b, nullptr, t);
    }
    if (t % 1000 == 0) {
      last = evaluate(algo, *eval_env, seed + 77);
      best = std::max(best, last);
      std::printf("  seed %llu step %6d eval return %8.1f\n", static_cast<unsigned long long>(seed), t, last);
      std::fflush(stdout);
    }
  }
  return last;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string algo = argc > 1 ? argv[1] : "sac";
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 3;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 15000;
  const int warmup = argc > 4 ? std::atoi(argv[4]) : 1000;
  const std::string path = std::string(SIGLAB_PLUGIN_DIR) + "/siglab_pendulum.so";
  void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    std::fprintf(stderr, "cannot load %s: %s\n", path.c_str(), dlerror());
    return 1;
  }
  auto entry = reinterpret_cast<siglab_plugin_entry_fn>(dlsym(lib, SIGLAB_PLUGIN_ENTRY_SYMBOL));
  const siglab_plugin_descriptor* d = entry(SIGLAB_ABI_VERSION);
  const siglab_component* c = d->components[0];
  std::printf("# %s on pendulum: %d seeds, %d steps, %d random warm-up steps\n", algo.c_str(), seeds, steps, warmup);
  int solved = 0;
  for (int s = 1; s <= seeds; ++s) {
    double final_return;
    if (algo == "sac") {
      algorithms::Sac a(algorithms::SacConfig::defaults(), 3, 1, s);
      final_return = run(a, c, s, steps, warmup);
    } else {
      algorithms::Td3 a(algorithms::Td3Config::defaults(), 3, 1, s);
      final_return = run(a, c, s, steps, warmup);
    }
    solved += final_return > -200;
    std::printf("seed %d final eval return %.1f\n", s, final_return);
  }
  std::printf("%d of %d seeds above -200 at step %d\n", solved, seeds, steps);
  dlclose(lib);
  return 0;
}
