#include <siglab/plugin/instances.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <utility>

namespace siglab::plugin {
namespace {

// Every kind's table begins with these five fields in this order (see siglab/abi/plugin.h), so the
// shared plumbing reads them through one view.
struct TableHead {
  uint32_t struct_size;
  uint32_t abi_version;
  siglab_status (*create)(const siglab_create_args*, siglab_instance**);
  void (*destroy)(siglab_instance*);
  const char* (*last_error)(siglab_instance*);
};

const TableHead* head_of(const Component& c) { return static_cast<const TableHead*>(c.c->api); }

}  // namespace

Instance::Instance(const Component& component, const std::string& config_json, uint64_t seed,
                   const siglab_host* host, const siglab_env_spec* env_spec)
    : component_(component) {
  char error[2048] = {0};
  siglab_create_args args{};
  args.struct_size = sizeof(args);
  args.abi_version = SIGLAB_ABI_VERSION;
  args.host = host;
  args.config_json = config_json.c_str();
  args.seed = seed;
  args.env_spec = env_spec;
  args.error = error;
  args.error_capacity = sizeof error;
  const siglab_status status = head_of(component_)->create(&args, &handle_);
  if (status != SIGLAB_OK || handle_ == nullptr) {
    handle_ = nullptr;
    throw PluginError(label() + ": " + (error[0] ? error : "create failed with status " + std::to_string(status)));
  }
}

Instance::Instance(Instance&& other) noexcept
    : handle_(std::exchange(other.handle_, nullptr)), component_(other.component_) {}

Instance::~Instance() {
  if (handle_) head_of(component_)->destroy(handle_);
}

std::string Instance::label() const { return std::string(kind_name(component_.kind())) + " '" + component_.name() + "'"; }

const void* Instance::extension(const char* id) const {
  switch (component_.kind()) {
    case SIGLAB_KIND_ENV: return static_cast<const siglab_env_api*>(component_.c->api)->get_extension(handle_, id);
    case SIGLAB_KIND_ALGORITHM:
      return static_cast<const siglab_algorithm_api*>(component_.c->api)->get_extension(handle_, id);
    case SIGLAB_KIND_GENERATOR:
      return static_cast<const siglab_generator_api*>(component_.c->api)->get_extension(handle_, id);
    default: return nullptr;
  }
}

namespace {

// save_state and load_state sit at a different place in each kind's table.
struct StateCalls {
  siglab_status (*save)(siglab_instance*, void*, size_t, size_t*);
  siglab_status (*load)(siglab_instance*, const void*, size_t);
};

template <class Api>
StateCalls state_calls_of(const void* api) {
  const auto* a = static_cast<const Api*>(api);
  return {a->save_state, a->load_state};
}

StateCalls state_calls(const Component& c) {
  switch (c.kind()) {
    case SIGLAB_KIND_ENV: return state_calls_of<siglab_env_api>(c.c->api);
    case SIGLAB_KIND_ALGORITHM: return state_calls_of<siglab_algorithm_api>(c.c->api);
    case SIGLAB_KIND_GENERATOR: return state_calls_of<siglab_generator_api>(c.c->api);
    default: return {nullptr, nullptr};
  }
}

}  // namespace

std::vector<uint8_t> Instance::save_state() const {
  const StateCalls calls = state_calls(component_);
  if (!calls.save) throw PluginError(label() + ": save_state: not in its table");
  size_t needed = 0;
  const siglab_status probe = calls.save(handle_, nullptr, 0, &needed);
  if (probe != SIGLAB_E_BUFFER_TOO_SMALL && probe != SIGLAB_OK) check(probe, "save_state");
  std::vector<uint8_t> bytes(needed);
  check(calls.save(handle_, bytes.data(), bytes.size(), &needed), "save_state");
  bytes.resize(needed);
  return bytes;
}

void Instance::load_state(std::span<const uint8_t> bytes) {
  const StateCalls calls = state_calls(component_);
  if (!calls.load) throw PluginError(label() + ": load_state: not in its table");
  check(calls.load(handle_, bytes.data(), bytes.size()), "load_state");
}

void Instance::check(siglab_status status, const char* call) const {
  if (status == SIGLAB_OK) return;
  const char* message = head_of(component_)->last_error(handle_);
  throw PluginError(label() + ": " + call + ": " + (message && *message ? message : "failed") + " (status " +
                    std::to_string(status) + ")",
                    status);
}

// --- environments ---------------------------------------------------------------------------

EnvInstance::EnvInstance(const Component& component, const std::string& config_json, uint64_t seed,
                         const siglab_host* host)
    : Instance(component, config_json, seed, host, nullptr) {
  siglab_env_spec s{};
  s.struct_size = sizeof(s);
  check(api()->get_spec(handle_, &s), "get_spec");
  spec_ = sdk::EnvSpec::from_view(s);
  if (spec_.obs_dim == 0 || spec_.act_dim == 0 || spec_.horizon == 0)
    throw PluginError(label() + ": spec has obs_dim, act_dim or horizon 0");
  if (spec_.act_low.size() != spec_.act_dim || spec_.act_high.size() != spec_.act_dim)
    throw PluginError(label() + ": spec lacks action bounds");
}

const siglab_env_api* EnvInstance::api() const { return static_cast<const siglab_env_api*>(component().c->api); }

// What an env hands back is checked here, once for every command that drives an env: a NaN
// reward or observation would otherwise reach the replay buffer and surface later as the
// algorithm's diverged loss, blaming the wrong plugin.
void EnvInstance::check_observation(const float* obs, const char* call) const {
  for (uint32_t i = 0; i < spec_.obs_dim; ++i)
    if (!std::isfinite(obs[i]))
      throw PluginError(label() + ": " + call + " returned a non-finite observation (entry " + std::to_string(i) +
                            " is " + std::to_string(obs[i]) + ")",
                        SIGLAB_E_NUMERIC);
}

void EnvInstance::check_reward(float reward) const {
  if (!std::isfinite(reward))
    throw PluginError(label() + ": step returned a non-finite reward (" + std::to_string(reward) + ")", SIGLAB_E_NUMERIC);
  if (spec_.reward_levels.empty()) return;
  for (float level : spec_.reward_levels)
    if (std::fabs(reward - level) <= 1e-6f * std::max(1.0f, std::fabs(level))) return;
  std::string levels;
  for (float level : spec_.reward_levels) levels += (levels.empty() ? "" : ", ") + std::to_string(level);
  throw PluginError(label() + ": step returned reward " + std::to_string(reward) +
                    ", which is none of the levels its spec declares (" + levels + ")");
}

void EnvInstance::reset(uint64_t seed, float* obs) {
  check(api()->reset(handle_, seed, obs, spec_.obs_dim), "reset");
  check_observation(obs, "reset");
}

siglab_step_result EnvInstance::step(const float* act, float* next_obs) {
  siglab_step_result r{};
  r.struct_size = sizeof(r);
  check(api()->step(handle_, act, spec_.act_dim, next_obs, spec_.obs_dim, &r), "step");
  check_observation(next_obs, "step");
  check_reward(r.reward);
  return r;
}

void EnvInstance::demo_act(float* act) { check(api()->demo_act(handle_, act, spec_.act_dim), "demo_act"); }

// --- algorithms -----------------------------------------------------------------------------

namespace {
// Algorithms and generators see actions in [-1,1]: the host rescales to the env's bounds. The
// view only has to live through the create call, which copies it.
const siglab_env_spec* normalised_spec(const sdk::EnvSpec& spec) {
  static thread_local sdk::EnvSpec storage;
  static thread_local siglab_env_spec view;
  storage = spec;
  storage.act_low.assign(spec.act_dim, -1.0f);
  storage.act_high.assign(spec.act_dim, 1.0f);
  view = storage.view();
  return &view;
}
}  // namespace

AlgorithmInstance::AlgorithmInstance(const Component& component, const std::string& config_json, uint64_t seed,
                                     const siglab_host* host, const sdk::EnvSpec& spec)
    : Instance(component, config_json, seed, host, normalised_spec(spec)), spec_(spec) {
  info_.struct_size = sizeof(info_);
  check(api()->get_info(handle_, &info_), "get_info");
  if (info_.seq_len == 0) info_.seq_len = 1;
}

const siglab_algorithm_api* AlgorithmInstance::api() const {
  return static_cast<const siglab_algorithm_api*>(component().c->api);
}

void AlgorithmInstance::act(const float* obs, uint32_t n, bool deterministic, float* act) {
  check(api()->act(handle_, obs, n, spec_.obs_dim, deterministic ? 1 : 0, act, spec_.act_dim), "act");
}

void AlgorithmInstance::update(const siglab_batch& batch, const siglab_batch* demos, int64_t timestep) {
  check(api()->update(handle_, &batch, demos, timestep), "update");
}

// --- generators -----------------------------------------------------------------------------

GeneratorInstance::GeneratorInstance(const Component& component, const std::string& config_json, uint64_t seed,
                                     const siglab_host* host, const sdk::EnvSpec& spec)
    : Instance(component, config_json, seed, host, normalised_spec(spec)) {}

const siglab_generator_api* GeneratorInstance::api() const {
  return static_cast<const siglab_generator_api*>(component().c->api);
}

void GeneratorInstance::train(const siglab_sampler& real, int64_t timestep) {
  check(api()->train(handle_, &real, timestep), "train");
}

siglab_advice advice_as_read(siglab_advice a, uint32_t plugin_abi_version) {
  const bool v13 = SIGLAB_ABI_MINOR(plugin_abi_version) >= 3;
  auto covers = [&](size_t offset, size_t size) { return v13 && a.struct_size >= offset + size; };
  if (!covers(offsetof(siglab_advice, imagined_capacity), sizeof(a.imagined_capacity))) a.imagined_capacity = 0;
  if (!covers(offsetof(siglab_advice, updates_per_step), sizeof(a.updates_per_step))) a.updates_per_step = 0;
  return a;
}

siglab_advice GeneratorInstance::advise(int64_t timestep) {
  siglab_advice a{};
  a.struct_size = sizeof(a);
  check(api()->advise(handle_, timestep, &a), "advise");
  return advice_as_read(a, api()->abi_version);
}

void GeneratorInstance::imagine(const siglab_sampler& starts, const siglab_policy& policy,
                                const siglab_transition_sink& sink, int64_t timestep) {
  check(api()->imagine(handle_, &starts, &policy, &sink, timestep), "imagine");
}

}  // namespace siglab::plugin
