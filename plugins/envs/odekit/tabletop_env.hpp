// odekit: the part of a table-top task (Extraction, Push) that is the same in each: the config
// keys horizon, substeps, physics_dt and quickstep_iterations, the spec's shared fields, the
// reset and step guards, the palm target's integration and clipping, the control step with its
// finiteness check, the 27-value observation, the scene extension and the checkpoint. A task
// builds its scene, says what an action does besides moving the palm, and scores the state.
#pragma once

#include "odekit/scene.hpp"
#include "odekit/tabletop.hpp"

#include <siglab/sdk/components.hpp>
#include <siglab/sdk/random.hpp>

#include <array>
#include <memory>
#include <span>
#include <string>

namespace odekit {

// The keys every table-top task takes; a task's own schema is this one extended (extend_schema:
// Push's horizon default, Extraction's finger_force).
inline constexpr const char* kTabletopConfigSchema = R"json({
    "type": "object", "additionalProperties": false,
    "properties": {
      "horizon": {"type": "integer", "default": 50, "minimum": 1, "maximum": 100000,
                  "description": "steps until the episode is truncated"},
      "substeps": {"type": "integer", "default": 20, "minimum": 1, "maximum": 1000,
                   "description": "physics steps per env step"},
      "physics_dt": {"type": "number", "default": 0.005, "minimum": 0.0005, "maximum": 0.01,
                     "description": "physics step [s]; control_dt = substeps * physics_dt"},
      "quickstep_iterations": {"type": "integer", "default": 0, "minimum": 0, "maximum": 1000,
                               "description": "0: dWorldStep (direct solver, default); n > 0: dWorldQuickStep with n iterations"}
    }})json";

// What differs between the tasks in the shared part.
struct TabletopTask {
  const char* name = "";          // in error messages
  uint32_t magic = 0;             // first word of a checkpoint
  uint32_t act_dim = 2;           // the first move_axes values move the palm target
  int move_axes = 2;              // 2 (x, y; z stays) or 3 (x, y, z)
  double move_scale = 0.05;       // palm target step per unit of action [m]
  Vec3 palm_start{0, 0, 0};       // [m], world frame
  Vec3 low{0, 0, 0}, high{0, 0, 0};  // palm target limits relative to palm_start [m]
  const char* config_schema = kTabletopConfigSchema;  // the task's whole schema (its defaults)
};

class TabletopEnv : public siglab::sdk::Env {
 public:
  TabletopEnv(const siglab::sdk::Context& ctx, const TabletopTask& task);
  ~TabletopEnv() override;

  // Obs 27, act in [-1, 1], horizon, a demonstrator, control_dt; task_spec adds the rest.
  siglab::sdk::EnvSpec spec() const override;
  void reset(uint64_t seed, std::span<float> obs) override;
  siglab::sdk::StepResult step(std::span<const float> act, std::span<float> next_obs) override;
  // The scene extension (siglab.env.scene/1): shapes of the current state, for drawing.
  const void* extension(const char* id) const override { return scene_.get(id); }
  // Checkpoints: the bodies' dynamic state, the palm target, step count, RNG and dRand state,
  // then the task's own fields. Exact: a loaded instance (the same or a fresh one) continues bit
  // for bit like the saved one (dWorldStep keeps no other state).
  std::vector<uint8_t> save_state() const override;
  void load_state(std::span<const uint8_t> bytes) override;

  // For tests: the scene after reset.
  World& world() { return *world_; }
  Gripper& gripper() { return *gripper_; }
  const std::array<Box, 3>& blocks() const { return blocks_; }

 protected:
  // Reward levels with their terminal and success flags, and the demo count.
  virtual void task_spec(siglab::sdk::EnvSpec& s) const = 0;
  // Draws the episode's randomness from rng() and builds the scene (make_world, blocks_,
  // gripper_ with gripper_params()); resets the task's own episode state.
  virtual void build_episode() = 0;
  // Builds the scene a checkpoint is loaded into (its bodies' states are overwritten).
  virtual void build_for_load() = 0;
  // What an action does besides moving the palm target (a: the action clipped to [-1, 1]).
  virtual void apply_rest(std::span<const double> /*a*/) {}
  // Reward, terminated and success for the state after a step (truncation is added here).
  virtual siglab::sdk::StepResult score() const = 0;
  // The task's own checkpoint fields, after the shared ones.
  virtual void save_rest(StateWriter& /*out*/) const {}
  virtual void load_rest(StateReader& /*in*/) {}

  // Throws SIGLAB_E_BAD_STATE before reset or after the episode ended.
  void require_running(const char* what) const;
  // A fresh world (the gripper, which lives in the old one, is dropped first).
  void make_world(const WorldParams& params);
  // The configured world parameters (solver; failed LCP substeps redone).
  const WorldParams& world_params() const { return world_params_; }
  // The palm's start and its speed cap: a full action's speed, that of the interpolated target.
  GripperParams gripper_params() const;
  siglab::sdk::Rng& rng() { return rng_; }
  const std::string& task_name() const { return name_; }

  std::unique_ptr<World> world_;
  std::unique_ptr<Gripper> gripper_;
  std::array<Box, 3> blocks_{};

 private:
  void scene(std::vector<siglab_scene_shape>& out) const;

  siglab::sdk::Host host_;
  TabletopTask task_;
  std::string name_;
  uint32_t horizon_;
  int substeps_;
  double dt_;
  WorldParams world_params_;
  siglab::sdk::Rng rng_;
  Vec3 target_{};  // palm target, world frame
  uint32_t steps_ = 0;
  bool done_ = false;
  SceneExtension scene_{[this](std::vector<siglab_scene_shape>& out) { scene(out); }};
};

}  // namespace odekit
