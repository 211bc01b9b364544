// Test helpers: an env instance held through the SDK's C table, as the host holds one.
#pragma once

#include <siglab/sdk/plugin.hpp>
#include <siglab/sdk/random.hpp>

#include <cmath>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace siglab::test {

// A context with no config (every default) and no host, for task classes built directly.
inline sdk::Context default_context() {
  static siglab_create_args args{};
  args.struct_size = sizeof args;
  return sdk::Context(args);
}

// The SDK's C table of task class T, as its plugin library offers it.
template <class T>
const siglab_env_api* env_api() {
  return sdk::detail::env_table<T>();
}

// Steps a task class with its demonstrator from its current state until the episode ends or
// max_steps have run; returns the last step's result.
template <class E>
sdk::StepResult run_demonstrator(E& env, std::span<float> obs, std::span<float> act, int max_steps) {
  sdk::StepResult r;
  for (int t = 0; t < max_steps && !r.terminated; ++t) {
    env.demo_act(act);
    r = env.step(act, obs);
  }
  return r;
}

class CEnv {
 public:
  CEnv(const siglab_env_api* api, const std::string& config = "{}") : api_(api) {
    siglab_create_args args{};
    args.struct_size = sizeof args;
    args.abi_version = SIGLAB_ABI_VERSION;
    args.config_json = config.c_str();
    args.seed = 1;
    char error[512] = "";
    args.error = error;
    args.error_capacity = sizeof error;
    status_ = api_->create(&args, &env_);
    error_ = error;
    if (status_ == SIGLAB_OK) {
      spec_.struct_size = sizeof spec_;
      api_->get_spec(env_, &spec_);
      obs.resize(spec_.obs_dim);
      act.resize(spec_.act_dim);
    }
  }
  ~CEnv() {
    if (env_) api_->destroy(env_);
  }
  CEnv(const CEnv&) = delete;
  CEnv& operator=(const CEnv&) = delete;

  bool ok() const { return status_ == SIGLAB_OK; }
  siglab_status create_status() const { return status_; }
  const std::string& create_error() const { return error_; }
  const siglab_env_spec& spec() const { return spec_; }
  siglab_instance* handle() const { return env_; }
  const siglab_env_api* api() const { return api_; }

  siglab_status reset(uint64_t seed) { return api_->reset(env_, seed, obs.data(), spec_.obs_dim); }
  siglab_status step() { return step(act.data(), spec_.act_dim); }
  siglab_status step(const float* a, uint32_t n) {
    result = siglab_step_result{};
    result.struct_size = sizeof result;
    return api_->step(env_, a, n, obs.data(), spec_.obs_dim, &result);
  }
  siglab_status demo() { return api_->demo_act(env_, act.data(), spec_.act_dim); }
  void random_action(sdk::Rng& rng) {
    for (float& a : act) a = static_cast<float>(rng.uniform(-1.0, 1.0));
  }
  std::string last_error() const { return api_->last_error(env_); }
  bool ended() const { return result.terminated || result.truncated; }

  std::vector<float> obs, act;
  siglab_step_result result{};

 private:
  const siglab_env_api* api_;
  siglab_instance* env_ = nullptr;
  siglab_status status_;
  std::string error_;
  siglab_env_spec spec_{};
};

// FNV-1a over raw bytes.
inline uint64_t fnv1a(const void* data, size_t n, uint64_t h = 0xcbf29ce484222325ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

// Hash of `steps` steps of seeded random actions; an episode that ends is reset with the next seed.
inline uint64_t trajectory_hash(CEnv& env, uint64_t seed, int steps) {
  sdk::Rng rng(seed * 7919 + 1);
  uint64_t h = 0xcbf29ce484222325ull;
  if (env.reset(seed) != SIGLAB_OK) throw std::runtime_error(env.last_error());
  h = fnv1a(env.obs.data(), env.obs.size() * sizeof(float), h);
  for (int t = 0; t < steps; ++t) {
    env.random_action(rng);
    if (env.step() != SIGLAB_OK) throw std::runtime_error(env.last_error());
    h = fnv1a(env.obs.data(), env.obs.size() * sizeof(float), h);
    h = fnv1a(&env.result.reward, sizeof(float), h);
    if (env.ended() && env.reset(++seed) != SIGLAB_OK) throw std::runtime_error(env.last_error());
  }
  return h;
}

// Plays `episodes` seeded episodes (seeds first_seed, first_seed + 1, ...) with the demonstrator or
// uniform random actions (drawn from an Rng seeded with first_seed). on_step(t) is called after the
// reset (t = 0) and after every step; returning false stops everything. on_end() after each episode.
template <class OnStep, class OnEnd>
void play_episodes(CEnv& env, int episodes, bool demo, uint64_t first_seed, OnStep on_step, OnEnd on_end) {
  sdk::Rng rng(first_seed);
  for (int e = 0; e < episodes; ++e) {
    if (env.reset(first_seed + e) != SIGLAB_OK) throw std::runtime_error(env.last_error());
    int t = 0;
    if (!on_step(t)) return;
    do {
      if (demo) {
        if (env.demo() != SIGLAB_OK) throw std::runtime_error(env.last_error());
      } else {
        env.random_action(rng);
      }
      if (env.step() != SIGLAB_OK) throw std::runtime_error(env.last_error());
      if (!on_step(++t)) return;
    } while (!env.ended());
    on_end();
  }
}

// The first observation entry whose declared bound is infinite on either side, or -1 (also -1
// when the spec declares no bounds: the caller checks that separately).
inline int first_unbounded_entry(const siglab_env_spec& spec) {
  if (spec.obs_low == nullptr || spec.obs_high == nullptr) return -1;
  for (uint32_t i = 0; i < spec.obs_dim; ++i)
    if (!std::isfinite(spec.obs_low[i]) || !std::isfinite(spec.obs_high[i])) return static_cast<int>(i);
  return -1;
}

// The first observation entry outside the bounds the spec declares (ABI 1.2), as "entry i = v at
// step t"; empty when every observation stayed inside them (or the spec declares none).
inline std::string obs_bounds_violation(CEnv& env, int episodes, bool demo, uint64_t first_seed = 300) {
  const siglab_env_spec& spec = env.spec();
  if (spec.obs_low == nullptr || spec.obs_high == nullptr) return "";
  std::string violation;
  auto inside = [&](int t) {
    for (uint32_t i = 0; i < spec.obs_dim; ++i)
      if (!(env.obs[i] >= spec.obs_low[i] && env.obs[i] <= spec.obs_high[i])) {
        violation = "entry " + std::to_string(i) + " = " + std::to_string(env.obs[i]) + " at step " + std::to_string(t);
        return false;
      }
    return true;
  };
  play_episodes(env, episodes, demo, first_seed, inside, [] {});
  return violation;
}

// Fraction of `episodes` seeded episodes that end in success, with the demonstrator or uniform
// random actions.
inline double success_rate(CEnv& env, int episodes, bool demo, uint64_t first_seed = 100) {
  int successes = 0;
  play_episodes(env, episodes, demo, first_seed, [](int) { return true; },
                [&] { successes += env.result.success ? 1 : 0; });
  return static_cast<double>(successes) / episodes;
}

}  // namespace siglab::test
