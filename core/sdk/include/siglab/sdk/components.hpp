// siglab SDK: the base classes a plugin author derives from. Override what the kind needs; the
// defaults of optional functions report SIGLAB_E_UNSUPPORTED.
//
// Each class also declares four static strings the SDK publishes in the component descriptor:
//   static constexpr const char* name = "pendulum";        // unique, [a-z0-9_-]+
//   static constexpr const char* version = "1.0.0";
//   static constexpr const char* description = "...";
//   static constexpr const char* config_schema = R"({"type":"object", ...})";
// and a constructor taking `const siglab::sdk::Context&`.
#pragma once

#include <siglab/sdk/callbacks.hpp>
#include <siglab/sdk/context.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace siglab::sdk {

// Shared by every kind: opaque state for checkpoints.
class Component {
 public:
  virtual ~Component() = default;
  virtual std::vector<uint8_t> save_state() const {
    throw Error(SIGLAB_E_UNSUPPORTED, "this component cannot save its state");
  }
  virtual void load_state(std::span<const uint8_t> /*bytes*/) {
    throw Error(SIGLAB_E_UNSUPPORTED, "this component cannot load a state");
  }
  // Optional capability by string id with a revision ("siglab.env.scene/1"): a table the
  // component owns, valid until it is destroyed, or nullptr when not offered.
  virtual const void* extension(const char* /*id*/) const { return nullptr; }
};

class Env : public Component {
 public:
  static constexpr int32_t kind = SIGLAB_KIND_ENV;
  // Fixed for the instance's life; called once after construction.
  virtual EnvSpec spec() const = 0;
  // obs and act have exactly the spec's lengths and act holds only finite values (the SDK checks).
  virtual void reset(uint64_t seed, std::span<float> obs) = 0;
  virtual StepResult step(std::span<const float> act, std::span<float> next_obs) = 0;
  virtual void demo_act(std::span<float> /*act*/) {
    throw Error(SIGLAB_E_UNSUPPORTED, "this environment has no scripted demonstrator");
  }
};

class Algorithm : public Component {
 public:
  static constexpr int32_t kind = SIGLAB_KIND_ALGORITHM;
  virtual AlgorithmInfo info() const = 0;
  // obs: n x obs_dim, act: n x act_dim, actions in [-1,1].
  virtual void act(const float* obs, uint32_t n, bool deterministic, float* act) = 0;
  virtual void update(const siglab_batch& batch, const siglab_batch* demos, int64_t timestep) = 0;
};

class Generator : public Component {
 public:
  static constexpr int32_t kind = SIGLAB_KIND_GENERATOR;
  virtual void train(const Sampler& real, int64_t timestep) = 0;
  virtual Advice advise(int64_t timestep) = 0;
  virtual void imagine(const Sampler& starts, const Policy& policy, const TransitionSink& sink,
                       int64_t timestep) = 0;
};

}  // namespace siglab::sdk
