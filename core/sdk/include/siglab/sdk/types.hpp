// siglab SDK: C++ value types a plugin author works with instead of the C structs.
#pragma once

#include <siglab/abi/plugin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace siglab::sdk {

// Throw this from plugin code to return a specific status; any other exception becomes
// SIGLAB_E_INTERNAL. The SDK catches everything at the C boundary.
class Error : public std::runtime_error {
 public:
  Error(siglab_status status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  siglab_status status() const noexcept { return status_; }

 private:
  siglab_status status_;
};

// The task description (siglab_env_spec with owned storage).
struct EnvSpec {
  uint32_t obs_dim = 0;
  uint32_t act_dim = 0;
  uint32_t horizon = 0;
  std::vector<float> act_low, act_high;  // (act_dim) env units
  std::vector<float> reward_levels;      // empty = continuous reward
  std::vector<uint8_t> level_terminal;   // (levels) 1 if that level ends the episode
  std::vector<uint8_t> level_success;    // (levels) 1 if that level is success
  bool has_demonstrator = false;
  double control_dt = 0.0;
  uint32_t demo_episodes = 0;  // the task's default demonstrator episodes (0: none declared)
  // (obs_dim each, or both empty: no bounds declared) the world's range of every observation
  // entry; +-infinity for an unbounded one. ABI 1.2.
  std::vector<float> obs_low, obs_high;

  bool has_obs_bounds() const { return !obs_low.empty() && obs_low.size() == obs_high.size(); }
  // Declares entries [first, first + count) to lie in [lo, hi]; entries never declared stay
  // unbounded (+-infinity). Call after setting obs_dim.
  void bound_obs(uint32_t first, uint32_t count, float lo, float hi) {
    if (obs_low.size() != obs_dim) {
      obs_low.assign(obs_dim, -std::numeric_limits<float>::infinity());
      obs_high.assign(obs_dim, std::numeric_limits<float>::infinity());
    }
    if (first > obs_dim || count > obs_dim - first) throw std::out_of_range("bound_obs: entries past obs_dim");
    for (uint32_t i = first; i < first + count; ++i) {
      obs_low[i] = lo;
      obs_high[i] = hi;
    }
  }

  // A C view whose pointers stay valid while this object lives.
  siglab_env_spec view() const {
    siglab_env_spec s{};
    s.struct_size = sizeof(s);
    s.obs_dim = obs_dim;
    s.act_dim = act_dim;
    s.horizon = horizon;
    s.act_low = act_low.data();
    s.act_high = act_high.data();
    s.reward_level_count = static_cast<uint32_t>(reward_levels.size());
    s.has_demonstrator = has_demonstrator ? 1u : 0u;
    s.reward_levels = reward_levels.data();
    s.level_terminal = level_terminal.data();
    s.level_success = level_success.data();
    s.control_dt = control_dt;
    s.demo_episodes = demo_episodes;
    s.obs_low = has_obs_bounds() ? obs_low.data() : nullptr;
    s.obs_high = has_obs_bounds() ? obs_high.data() : nullptr;
    return s;
  }

  // Copies a C spec, reading only the fields its struct_size covers.
  static EnvSpec from_view(const siglab_env_spec& s) {
    EnvSpec e;
    e.obs_dim = s.obs_dim;
    e.act_dim = s.act_dim;
    e.horizon = s.horizon;
    if (s.act_low) e.act_low.assign(s.act_low, s.act_low + s.act_dim);
    if (s.act_high) e.act_high.assign(s.act_high, s.act_high + s.act_dim);
    const uint32_t levels = s.reward_level_count;
    if (levels > 0 && s.reward_levels) e.reward_levels.assign(s.reward_levels, s.reward_levels + levels);
    if (levels > 0 && s.level_terminal) e.level_terminal.assign(s.level_terminal, s.level_terminal + levels);
    if (levels > 0 && s.level_success) e.level_success.assign(s.level_success, s.level_success + levels);
    e.level_terminal.resize(e.reward_levels.size(), 0);
    e.level_success.resize(e.reward_levels.size(), 0);
    e.has_demonstrator = s.has_demonstrator != 0;
    e.control_dt = s.control_dt;
    // ABI 1.1: a spec written by a 1.0 plugin ends before the field.
    if (s.struct_size >= offsetof(siglab_env_spec, demo_episodes) + sizeof(s.demo_episodes))
      e.demo_episodes = s.demo_episodes;
    // ABI 1.2: observation bounds, both or neither.
    if (s.struct_size >= offsetof(siglab_env_spec, obs_high) + sizeof(s.obs_high) && s.obs_low && s.obs_high) {
      e.obs_low.assign(s.obs_low, s.obs_low + s.obs_dim);
      e.obs_high.assign(s.obs_high, s.obs_high + s.obs_dim);
    }
    return e;
  }
};

struct StepResult {
  float reward = 0.0f;
  bool terminated = false;  // a true end: mask 0
  bool truncated = false;   // horizon reached: mask stays 1
  bool success = false;
};

struct AlgorithmInfo {
  uint32_t batch_size = 256;
  uint32_t seq_len = 1;
  bool wants_demos = false;
  uint32_t demo_batch_size = 0;
  uint32_t pretrain_updates = 0;
  bool mc_returns = false;
};

struct Advice {
  uint32_t horizon = 0;
  float sample_ratio = 0.0f;
  bool switch_ready = false;
  double model_loss = std::numeric_limits<double>::quiet_NaN();  // NaN: no model loss yet
  double loss_mean = 0.0;
  double loss_std = 0.0;
  // ABI 1.3 (a host older than 1.3 never sees them: the SDK writes up to the host's struct_size).
  uint64_t imagined_capacity = 0;  // the imagined buffer's capacity from now on; 0 keeps it
  uint32_t updates_per_step = 0;   // policy updates per timestep; 0: the host's default (1)
};

// The naming rules of the ABI (siglab/abi/common.h) for what a plugin reports: a scalar key is 1 to
// 63 bytes of [a-z0-9_/.] ("loss/critic"), an event kind 1 to 63 bytes of [a-z0-9_]. The database
// and the SQL over it rely on them; sdk::Host refuses a bad name at the call, the host at its
// callback (a C plugin's run then fails naming the key).
inline bool valid_report_name(const char* name, bool allow_path) {
  if (name == nullptr) return false;
  std::size_t n = 0;
  for (; name[n] != '\0'; ++n) {
    const char c = name[n];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || (allow_path && (c == '/' || c == '.'));
    if (!ok || n >= 63) return false;
  }
  return n > 0;
}
inline bool valid_scalar_key(const char* key) { return valid_report_name(key, true); }
inline bool valid_event_kind(const char* kind) { return valid_report_name(kind, false); }

// Copies `filled` into a caller struct whose first field is struct_size, writing no further than
// the caller's struct_size says and keeping that field as the caller set it.
template <class T>
void write_sized(T* out, const T& filled) {
  const uint32_t caller_size = out->struct_size;
  const size_t n = caller_size < sizeof(T) ? caller_size : sizeof(T);
  std::memcpy(static_cast<void*>(out), &filled, n);
  out->struct_size = caller_size;
}

// Two-call idiom for opaque state: copies bytes when they fit, else reports the size needed.
inline siglab_status write_state(const std::vector<uint8_t>& bytes, void* buffer, size_t capacity,
                                 size_t* needed) {
  if (needed) *needed = bytes.size();
  if (buffer == nullptr || capacity < bytes.size()) return SIGLAB_E_BUFFER_TOO_SMALL;
  if (!bytes.empty()) std::memcpy(buffer, bytes.data(), bytes.size());
  return SIGLAB_OK;
}

}  // namespace siglab::sdk
