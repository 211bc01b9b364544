#include <siglab/run/demonstrations.hpp>

#include <algorithm>

namespace siglab::run {

void to_env_units(const sdk::EnvSpec& spec, const float* a, float* out) {
  for (uint32_t i = 0; i < spec.act_dim; ++i) {
    const float u = std::clamp(a[i], -1.0f, 1.0f);
    out[i] = spec.act_low[i] + 0.5f * (u + 1.0f) * (spec.act_high[i] - spec.act_low[i]);
  }
}

void to_normalised(const sdk::EnvSpec& spec, const float* a, float* out) {
  for (uint32_t i = 0; i < spec.act_dim; ++i) {
    const float range = spec.act_high[i] - spec.act_low[i];
    out[i] = range > 0 ? std::clamp(2.0f * (a[i] - spec.act_low[i]) / range - 1.0f, -1.0f, 1.0f) : 0.0f;
  }
}

DemoEpisode run_demo_episode(plugin::EnvInstance& env, uint64_t seed) {
  const sdk::EnvSpec& spec = env.spec();
  std::vector<float> obs(spec.obs_dim), next(spec.obs_dim), act(spec.act_dim), env_act(spec.act_dim);
  DemoEpisode e;
  env.reset(seed, obs.data());
  for (uint32_t step = 0; step < spec.horizon; ++step) {
    env.demo_act(env_act.data());
    to_normalised(spec, env_act.data(), act.data());
    // The env gets exactly the action that is stored (after normalising and clipping).
    to_env_units(spec, act.data(), env_act.data());
    const siglab_step_result r = env.step(env_act.data(), next.data());
    e.obs.insert(e.obs.end(), obs.begin(), obs.end());
    e.act.insert(e.act.end(), act.begin(), act.end());
    e.reward.push_back(r.reward);
    e.next_obs.insert(e.next_obs.end(), next.begin(), next.end());
    e.mask.push_back(r.terminated ? 0.0f : 1.0f);
    e.ret += r.reward;
    ++e.length;
    e.success = e.success || r.success;
    obs = next;
    if (r.terminated || r.truncated) {
      e.terminal = r.terminated;
      break;
    }
  }
  return e;
}

}  // namespace siglab::run
