// siglab SDK: turns C++ component classes into a C-ABI plugin library with one macro line:
//
//   #include <siglab/sdk/plugin.hpp>
//   class Pendulum : public siglab::sdk::Env { ... };
//   SIGLAB_PLUGIN("siglab-pendulum", "1.0.0", Pendulum)
//
// The macro defines the library's only exported symbol, siglab_plugin_entry. Every C function the
// tables hold is a captureless lambda that forwards to the class and catches every exception, so
// nothing C++ crosses the boundary.
#pragma once

#include <siglab/sdk/components.hpp>

#include <cmath>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace siglab::sdk::detail {

// The C instance handle points at one of these.
template <class Base>
struct Instance {
  std::unique_ptr<Base> object;
  std::string last_error;
  EnvSpec spec;  // envs: keeps the spec's arrays alive for get_spec; others: dims to check
};

template <class Base>
Instance<Base>* self_of(siglab_instance* handle) {
  return reinterpret_cast<Instance<Base>*>(handle);
}

// Runs f and turns any exception into a status and message.
template <class F>
siglab_status guard(std::string& error, F&& f) noexcept {
  try {
    f();
    return SIGLAB_OK;
  } catch (const Error& e) {
    error = e.what();
    return e.status();
  } catch (const std::bad_alloc&) {
    // Mostly a size in the config (hidden layers, capacities) too large for this machine.
    error = "out of memory (std::bad_alloc): its config asks for more memory than there is; check its sizes";
    return SIGLAB_E_BAD_CONFIG;
  } catch (const std::length_error& e) {
    error = std::string("a size too large for a container (") + e.what() + "): check the sizes in its config";
    return SIGLAB_E_BAD_CONFIG;
  } catch (const std::exception& e) {
    error = e.what();
    return SIGLAB_E_INTERNAL;
  } catch (...) {
    error = "unknown exception";
    return SIGLAB_E_INTERNAL;
  }
}

inline void copy_error(const siglab_create_args* args, const std::string& message) {
  if (args == nullptr || args->error == nullptr || args->error_capacity == 0) return;
  const size_t n = message.size() < args->error_capacity - 1 ? message.size() : args->error_capacity - 1;
  std::memcpy(args->error, message.data(), n);
  args->error[n] = '\0';
}

inline void require(bool condition, siglab_status status, const char* message) {
  if (!condition) throw Error(status, message);
}

// create / destroy / last_error / save / load / get_extension are the same for every kind.
template <class T, class Base>
struct CommonTable {
  static siglab_status create(const siglab_create_args* args, siglab_instance** out) {
    std::string error;
    const siglab_status status = guard(error, [&] {
      require(args != nullptr && out != nullptr, SIGLAB_E_INVALID_ARGUMENT, "create: NULL argument");
      require(args->struct_size >= sizeof(siglab_create_args), SIGLAB_E_INVALID_ARGUMENT,
              "create: siglab_create_args too small");
      auto instance = std::make_unique<Instance<Base>>();
      instance->object = std::make_unique<T>(Context(*args));
      if constexpr (std::is_base_of_v<Env, T>) instance->spec = instance->object->spec();
      else if (args->env_spec) instance->spec = EnvSpec::from_view(*args->env_spec);
      *out = reinterpret_cast<siglab_instance*>(instance.release());
    });
    if (status != SIGLAB_OK) copy_error(args, error);
    return status;
  }
  static void destroy(siglab_instance* handle) { delete self_of<Base>(handle); }
  static const char* last_error(siglab_instance* handle) {
    return handle ? self_of<Base>(handle)->last_error.c_str() : "NULL instance";
  }
  static siglab_status save_state(siglab_instance* handle, void* buffer, size_t capacity, size_t* needed) {
    auto* self = self_of<Base>(handle);
    siglab_status result = SIGLAB_OK;
    const siglab_status status = guard(self->last_error, [&] {
      result = write_state(self->object->save_state(), buffer, capacity, needed);
    });
    if (status != SIGLAB_OK) return status;
    if (result == SIGLAB_E_BUFFER_TOO_SMALL) self->last_error = "state buffer too small";
    return result;
  }
  static siglab_status load_state(siglab_instance* handle, const void* buffer, size_t size) {
    auto* self = self_of<Base>(handle);
    return guard(self->last_error, [&] {
      self->object->load_state(std::span<const uint8_t>(static_cast<const uint8_t*>(buffer), size));
    });
  }
  static const void* get_extension(siglab_instance* handle, const char* id) {
    if (handle == nullptr || id == nullptr) return nullptr;
    try {
      return self_of<Base>(handle)->object->extension(id);
    } catch (...) {
      return nullptr;
    }
  }
};

inline void require_finite(std::span<const float> values, const char* what) {
  for (float v : values)
    if (!std::isfinite(v)) throw Error(SIGLAB_E_INVALID_ARGUMENT, std::string(what) + " holds NaN or Inf");
}

template <class T>
const siglab_env_api* env_table() {
  using C = CommonTable<T, Env>;
  static const siglab_env_api api = {
      sizeof(siglab_env_api), SIGLAB_ABI_VERSION, &C::create, &C::destroy, &C::last_error,
      // get_spec
      [](siglab_instance* h, siglab_env_spec* out) -> siglab_status {
        auto* self = self_of<Env>(h);
        return guard(self->last_error, [&] {
          require(out != nullptr, SIGLAB_E_INVALID_ARGUMENT, "get_spec: NULL out");
          write_sized(out, self->spec.view());
        });
      },
      // reset
      [](siglab_instance* h, uint64_t seed, float* obs, uint32_t obs_dim) -> siglab_status {
        auto* self = self_of<Env>(h);
        return guard(self->last_error, [&] {
          require(obs != nullptr && obs_dim == self->spec.obs_dim, SIGLAB_E_INVALID_ARGUMENT,
                  "reset: obs buffer missing or of the wrong length");
          self->object->reset(seed, std::span<float>(obs, obs_dim));
        });
      },
      // step
      [](siglab_instance* h, const float* act, uint32_t act_dim, float* next_obs, uint32_t obs_dim,
         siglab_step_result* result) -> siglab_status {
        auto* self = self_of<Env>(h);
        return guard(self->last_error, [&] {
          require(act != nullptr && act_dim == self->spec.act_dim, SIGLAB_E_INVALID_ARGUMENT,
                  "step: action missing or of the wrong length");
          require(next_obs != nullptr && obs_dim == self->spec.obs_dim, SIGLAB_E_INVALID_ARGUMENT,
                  "step: obs buffer missing or of the wrong length");
          require(result != nullptr, SIGLAB_E_INVALID_ARGUMENT, "step: NULL result");
          const std::span<const float> action(act, act_dim);
          require_finite(action, "step: action");
          const StepResult r = self->object->step(action, std::span<float>(next_obs, obs_dim));
          siglab_step_result c{};
          c.struct_size = sizeof(c);
          c.reward = r.reward;
          c.terminated = r.terminated;
          c.truncated = r.truncated;
          c.success = r.success;
          write_sized(result, c);
        });
      },
      // demo_act
      [](siglab_instance* h, float* act, uint32_t act_dim) -> siglab_status {
        auto* self = self_of<Env>(h);
        return guard(self->last_error, [&] {
          require(act != nullptr && act_dim == self->spec.act_dim, SIGLAB_E_INVALID_ARGUMENT,
                  "demo_act: action buffer missing or of the wrong length");
          self->object->demo_act(std::span<float>(act, act_dim));
        });
      },
      &C::save_state, &C::load_state, &C::get_extension};
  return &api;
}

template <class T>
const siglab_algorithm_api* algorithm_table() {
  using C = CommonTable<T, Algorithm>;
  static const siglab_algorithm_api api = {
      sizeof(siglab_algorithm_api), SIGLAB_ABI_VERSION, &C::create, &C::destroy, &C::last_error,
      // get_info
      [](siglab_instance* h, siglab_algorithm_info* out) -> siglab_status {
        auto* self = self_of<Algorithm>(h);
        return guard(self->last_error, [&] {
          require(out != nullptr, SIGLAB_E_INVALID_ARGUMENT, "get_info: NULL out");
          const AlgorithmInfo i = self->object->info();
          siglab_algorithm_info c{};
          c.struct_size = sizeof(c);
          c.batch_size = i.batch_size;
          c.seq_len = i.seq_len;
          c.wants_demos = i.wants_demos;
          c.demo_batch_size = i.demo_batch_size;
          c.pretrain_updates = i.pretrain_updates;
          c.mc_returns = i.mc_returns;
          write_sized(out, c);
        });
      },
      // act
      [](siglab_instance* h, const float* obs, uint32_t n, uint32_t obs_dim, int32_t deterministic,
         float* act, uint32_t act_dim) -> siglab_status {
        auto* self = self_of<Algorithm>(h);
        return guard(self->last_error, [&] {
          require(obs != nullptr && act != nullptr, SIGLAB_E_INVALID_ARGUMENT, "act: NULL buffer");
          require(obs_dim == self->spec.obs_dim && act_dim == self->spec.act_dim,
                  SIGLAB_E_INVALID_ARGUMENT, "act: obs_dim/act_dim differ from the task's spec");
          self->object->act(obs, n, deterministic != 0, act);
        });
      },
      // update
      [](siglab_instance* h, const siglab_batch* batch, const siglab_batch* demos,
         int64_t timestep) -> siglab_status {
        auto* self = self_of<Algorithm>(h);
        return guard(self->last_error, [&] {
          require(batch != nullptr, SIGLAB_E_INVALID_ARGUMENT, "update: NULL batch");
          self->object->update(*batch, demos, timestep);
        });
      },
      &C::save_state, &C::load_state, &C::get_extension};
  return &api;
}

template <class T>
const siglab_generator_api* generator_table() {
  using C = CommonTable<T, Generator>;
  static const siglab_generator_api api = {
      sizeof(siglab_generator_api), SIGLAB_ABI_VERSION, &C::create, &C::destroy, &C::last_error,
      // train
      [](siglab_instance* h, const siglab_sampler* real, int64_t timestep) -> siglab_status {
        auto* self = self_of<Generator>(h);
        return guard(self->last_error, [&] {
          require(real != nullptr, SIGLAB_E_INVALID_ARGUMENT, "train: NULL sampler");
          self->object->train(Sampler(real), timestep);
        });
      },
      // advise
      [](siglab_instance* h, int64_t timestep, siglab_advice* out) -> siglab_status {
        auto* self = self_of<Generator>(h);
        return guard(self->last_error, [&] {
          require(out != nullptr, SIGLAB_E_INVALID_ARGUMENT, "advise: NULL out");
          const Advice a = self->object->advise(timestep);
          siglab_advice c{};
          c.struct_size = sizeof(c);
          c.horizon = a.horizon;
          c.sample_ratio = a.sample_ratio;
          c.switch_ready = a.switch_ready;
          c.model_loss = a.model_loss;
          c.loss_mean = a.loss_mean;
          c.loss_std = a.loss_std;
          c.imagined_capacity = a.imagined_capacity;
          c.updates_per_step = a.updates_per_step;
          write_sized(out, c);
        });
      },
      // imagine
      [](siglab_instance* h, const siglab_sampler* starts, const siglab_policy* policy,
         const siglab_transition_sink* sink, int64_t timestep) -> siglab_status {
        auto* self = self_of<Generator>(h);
        return guard(self->last_error, [&] {
          require(starts && policy && sink, SIGLAB_E_INVALID_ARGUMENT, "imagine: NULL callback");
          self->object->imagine(Sampler(starts), Policy(policy), TransitionSink(sink), timestep);
        });
      },
      &C::save_state, &C::load_state, &C::get_extension};
  return &api;
}

template <class T>
const void* api_of() {
  if constexpr (std::is_base_of_v<Env, T>) return env_table<T>();
  else if constexpr (std::is_base_of_v<Algorithm, T>) return algorithm_table<T>();
  else if constexpr (std::is_base_of_v<Generator, T>) return generator_table<T>();
  else static_assert(std::is_base_of_v<Env, T>, "a component derives from sdk::Env, Algorithm or Generator");
}

template <class T>
const siglab_component* component() {
  static const siglab_component c = {sizeof(siglab_component), SIGLAB_ABI_VERSION, T::kind, 0u,
                                     T::name, T::version, T::description, T::config_schema,
                                     api_of<T>()};
  return &c;
}

// The same descriptor whatever the host's ABI: on another major the host reads its abi_version
// (struct_size and abi_version lead the struct in every major) and refuses the library saying
// which side to upgrade or rebuild; a NULL here would only say "declined".
template <class... Ts>
const siglab_plugin_descriptor* descriptor(const char* library_name, const char* library_version,
                                           uint32_t /*host_abi_version*/) {
  static const siglab_component* const components[] = {component<Ts>()...};
  static const siglab_plugin_descriptor d = {sizeof(siglab_plugin_descriptor), SIGLAB_ABI_VERSION,
                                             library_name, library_version,
                                             static_cast<uint32_t>(sizeof...(Ts)), components};
  return &d;
}

}  // namespace siglab::sdk::detail

// Declares the library's entry point offering the listed component classes.
#define SIGLAB_PLUGIN(LIBRARY_NAME, LIBRARY_VERSION, ...)                                          \
  extern "C" SIGLAB_EXPORT const siglab_plugin_descriptor* siglab_plugin_entry(                    \
      uint32_t host_abi_version) {                                                                 \
    return ::siglab::sdk::detail::descriptor<__VA_ARGS__>(LIBRARY_NAME, LIBRARY_VERSION,           \
                                                          host_abi_version);                       \
  }
