// Test doubles for the host callbacks a generator gets: a sampler over fixed transitions, a
// policy that returns a constant action, and a sink that records every trajectory.
#pragma once

#include <siglab/abi/batch.h>
#include <siglab/sdk/callbacks.hpp>

#include <vector>

namespace siglab::test {

// A plain (seq_len 1) batch over caller-owned row-major arrays.
inline siglab_batch batch_of(uint32_t n, int obs_dim, int act_dim, const float* obs, const float* act,
                             const float* reward, const float* next_obs, const float* mask) {
  siglab_batch b{};
  b.struct_size = sizeof b;
  b.n = n;
  b.seq_len = 1;
  b.obs_dim = uint32_t(obs_dim);
  b.act_dim = uint32_t(act_dim);
  b.obs = obs;
  b.act = act;
  b.reward = reward;
  b.next_obs = next_obs;
  b.mask = mask;
  return b;
}

// Transitions stored row-major; sample(n) returns rows 0,1,2,... cyclically (deterministic).
struct FakeReplay {
  int obs_dim, act_dim;
  std::vector<float> obs, act, reward, next_obs, mask;
  std::vector<float> s_obs, s_act, s_reward, s_next, s_mask;
  size_t cursor = 0;

  FakeReplay(int o, int a) : obs_dim(o), act_dim(a) {}
  void add(const std::vector<float>& s, const std::vector<float>& a, float r, const std::vector<float>& s2) {
    obs.insert(obs.end(), s.begin(), s.end());
    act.insert(act.end(), a.begin(), a.end());
    reward.push_back(r);
    next_obs.insert(next_obs.end(), s2.begin(), s2.end());
    mask.push_back(1.0f);
  }
  size_t size() const { return reward.size(); }

  siglab_batch sample(uint32_t n) {
    s_obs.resize(size_t(n) * obs_dim);
    s_act.resize(size_t(n) * act_dim);
    s_next.resize(size_t(n) * obs_dim);
    s_reward.resize(n);
    s_mask.resize(n);
    for (uint32_t i = 0; i < n; ++i, cursor = (cursor + 1) % size()) {
      std::copy_n(&obs[cursor * obs_dim], obs_dim, &s_obs[i * obs_dim]);
      std::copy_n(&act[cursor * act_dim], act_dim, &s_act[i * act_dim]);
      std::copy_n(&next_obs[cursor * obs_dim], obs_dim, &s_next[i * obs_dim]);
      s_reward[i] = reward[cursor];
      s_mask[i] = mask[cursor];
    }
    return batch_of(n, obs_dim, act_dim, s_obs.data(), s_act.data(), s_reward.data(), s_next.data(), s_mask.data());
  }

  siglab_sampler c_api() {
    return {sizeof(siglab_sampler), this,
            [](void* c, uint32_t n, uint32_t, siglab_batch* out) -> siglab_status {
              *out = static_cast<FakeReplay*>(c)->sample(n);
              return SIGLAB_OK;
            },
            [](void* c) -> uint64_t { return static_cast<FakeReplay*>(c)->size(); },
            nullptr, nullptr, nullptr};  // no sample_distinct, as a 1.1 host: the SDK falls back to sample
  }
};

struct ConstantPolicy {
  std::vector<float> action;
  int64_t calls = 0, rows = 0;
  siglab_policy c_api() {
    return {sizeof(siglab_policy), this,
            [](void* c, const float*, uint32_t n, uint32_t, int32_t, float* act, uint32_t act_dim) -> siglab_status {
              auto* p = static_cast<ConstantPolicy*>(c);
              ++p->calls;
              p->rows += n;
              for (uint32_t i = 0; i < n; ++i)
                for (uint32_t d = 0; d < act_dim; ++d) act[i * act_dim + d] = p->action[d];
              return SIGLAB_OK;
            },
            nullptr};
  }
};

struct RecordingSink {
  struct Trajectory {
    std::vector<float> obs, act, reward, next_obs, mask;
  };
  std::vector<Trajectory> trajectories;
  siglab_transition_sink c_api() {
    return {sizeof(siglab_transition_sink), this, [](void* c, const siglab_batch* t) -> siglab_status {
              Trajectory r;
              r.obs.assign(t->obs, t->obs + size_t(t->n) * t->obs_dim);
              r.act.assign(t->act, t->act + size_t(t->n) * t->act_dim);
              r.reward.assign(t->reward, t->reward + t->n);
              r.next_obs.assign(t->next_obs, t->next_obs + size_t(t->n) * t->obs_dim);
              r.mask.assign(t->mask, t->mask + t->n);
              static_cast<RecordingSink*>(c)->trajectories.push_back(std::move(r));
              return SIGLAB_OK;
            },
            nullptr};
  }
};

}  // namespace siglab::test

#include <map>
#include <string>

namespace siglab::test {

// A host that records scalars (all values per key) and events.
struct RecordingHost {
  std::map<std::string, std::vector<double>> scalars;
  std::vector<std::pair<std::string, std::string>> events;
  siglab_host host{};
  RecordingHost() {
    host.struct_size = sizeof host;
    host.abi_version = SIGLAB_ABI_VERSION;
    host.context = this;
    host.report_scalar = [](void* c, const char* key, double v) { static_cast<RecordingHost*>(c)->scalars[key].push_back(v); };
    host.report_event = [](void* c, const char* kind, const char* payload) {
      static_cast<RecordingHost*>(c)->events.emplace_back(kind, payload);
    };
  }
};

}  // namespace siglab::test
