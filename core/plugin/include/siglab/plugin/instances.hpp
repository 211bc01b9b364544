// RAII handles over plugin instances, for the host. Each holds its library alive, destroys its
// instance before the library can go, and turns error statuses into PluginError exceptions that
// name the component and carry the plugin's own message.
#pragma once

#include <siglab/plugin/library.hpp>

#include <siglab/sdk/types.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace siglab::plugin {

// Shared plumbing of the three kinds: create through the table, destroy, error text.
class Instance {
 public:
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;
  Instance(Instance&& other) noexcept;
  ~Instance();

  const Component& component() const { return component_; }
  std::string label() const;  // "algorithm 'sac'"
  // An optional capability by id ("siglab.env.scene/1"), or NULL if the plugin does not offer it.
  const void* extension(const char* id) const;
  // The instance's opaque checkpoint state (save_state / load_state of its table); a plugin that
  // cannot, or a state it refuses, is a PluginError naming the component.
  std::vector<uint8_t> save_state() const;
  void load_state(std::span<const uint8_t> bytes);

 protected:
  // Creates the instance; throws PluginError("algorithm 'sac': <the plugin's reason>").
  Instance(const Component& component, const std::string& config_json, uint64_t seed,
           const siglab_host* host, const siglab_env_spec* env_spec);
  // Throws PluginError with the plugin's last_error when status is not OK.
  void check(siglab_status status, const char* call) const;
  siglab_instance* handle_ = nullptr;

 private:
  Component component_;
};

class EnvInstance : public Instance {
 public:
  EnvInstance(const Component& component, const std::string& config_json, uint64_t seed,
              const siglab_host* host);
  const sdk::EnvSpec& spec() const { return spec_; }
  // reset and step refuse a non-finite observation or reward, and a reward outside the declared levels
  // (PluginError naming the env; status SIGLAB_E_NUMERIC for non-finite values).
  void reset(uint64_t seed, float* obs);
  siglab_step_result step(const float* act, float* next_obs);
  void demo_act(float* act);

 private:
  const siglab_env_api* api() const;
  void check_observation(const float* obs, const char* call) const;
  void check_reward(float reward) const;
  sdk::EnvSpec spec_;
};

class AlgorithmInstance : public Instance {
 public:
  AlgorithmInstance(const Component& component, const std::string& config_json, uint64_t seed,
                    const siglab_host* host, const sdk::EnvSpec& spec);
  const siglab_algorithm_info& info() const { return info_; }
  void act(const float* obs, uint32_t n, bool deterministic, float* act);
  void update(const siglab_batch& batch, const siglab_batch* demos, int64_t timestep);

 private:
  const siglab_algorithm_api* api() const;
  sdk::EnvSpec spec_;
  siglab_algorithm_info info_{};
};

// The advice as the host takes it from a generator whose table declares plugin_abi_version: an
// ABI 1.3 field (imagined_capacity, updates_per_step) counts only when that version's minor is 3 or
// later and the returned struct_size covers the field; otherwise it reads 0, the host's default.
// The host zeroes the struct and sets struct_size to its own size before advise, so a generator
// built for 1.1 or 1.2 (the SDK's write_sized stops at its own, shorter struct) leaves them 0.
siglab_advice advice_as_read(siglab_advice returned, uint32_t plugin_abi_version);

class GeneratorInstance : public Instance {
 public:
  GeneratorInstance(const Component& component, const std::string& config_json, uint64_t seed,
                    const siglab_host* host, const sdk::EnvSpec& spec);
  void train(const siglab_sampler& real, int64_t timestep);
  siglab_advice advise(int64_t timestep);  // read by advice_as_read
  void imagine(const siglab_sampler& starts, const siglab_policy& policy, const siglab_transition_sink& sink,
               int64_t timestep);

 private:
  const siglab_generator_api* api() const;
};

}  // namespace siglab::plugin
