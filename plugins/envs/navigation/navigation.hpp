// Navigation: a point mass crosses a wall through a 5-unit slit to reach a goal (MCAC's
// SlitPointBot, docs/tasks.md). The walls are ODE box geoms; the point's motion is the task's own
// kinematic update, so no physics step runs. State (x, y) in the box [0,180] x [0,150].
// Unlike MCAC, the walls reach past the box's edges and each step's whole segment is tested
// against them, so neither the box edge nor a wall corner is a way through (docs/tasks.md).
#pragma once

#include <odekit/scene.hpp>
#include <odekit/world.hpp>

#include <siglab/sdk/components.hpp>
#include <siglab/sdk/random.hpp>

namespace siglab::envs {

class Navigation final : public sdk::Env {
 public:
  static constexpr const char* name = "navigation";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description =
      "Point mass through a slit to a goal (MCAC Navigation): obs 2, act 2, horizon 100, rewards {-100,-1,0}";
  static constexpr const char* config_schema = R"({
    "type": "object", "additionalProperties": false,
    "properties": {
      "horizon": {"type": "integer", "default": 100, "minimum": 1, "maximum": 100000,
                  "description": "steps until the episode is truncated"},
      "noise_std": {"type": "number", "default": 0.125, "minimum": 0, "maximum": 10,
                    "description": "std of the Gaussian process noise added to each step [world units]"}
    }})";

  // World geometry (world units).
  static constexpr double kWidth = 180.0, kHeight = 150.0;
  static constexpr double kMaxStep = 3.0;  // world units per unit action
  static constexpr double kGoalX = 160.0, kGoalY = 75.0, kGoalRadius = 3.0;
  static constexpr double kStartX = 20.0, kStartY = 75.0;
  static constexpr float kCollisionReward = -100.0f;
  // The wall: x in [80, 100], the slit y in (40, 45). Both parts reach kWallOverhang past the
  // box's edge (y = 0, y = 150): the state is clamped to the box, so a wall that ended exactly on
  // the edge would leave the edge itself open (its face is not inside).
  static constexpr double kWallX0 = 80.0, kWallX1 = 100.0, kSlitY0 = 40.0, kSlitY1 = 45.0;
  static constexpr double kWallOverhang = 5.0;

  explicit Navigation(const sdk::Context& ctx);

  sdk::EnvSpec spec() const override;
  void reset(uint64_t seed, std::span<float> obs) override;
  sdk::StepResult step(std::span<const float> act, std::span<float> next_obs) override;
  void demo_act(std::span<float> act) override;
  // The scene extension (siglab.env.scene/1): shapes of the current state, for drawing.
  const void* extension(const char* id) const override { return scene_.get(id); }
  std::vector<uint8_t> save_state() const override;
  void load_state(std::span<const uint8_t> bytes) override;

  // True if (x, y) is strictly inside a wall (ODE box point depth > 0).
  bool in_wall(double x, double y) const;
  // True if the segment (x0, y0) -> (x1, y1) passes through the strict interior of a wall: the
  // collision test of a step (a step that cuts a wall corner collides, its end point aside).
  bool crosses_wall(double x0, double y0, double x1, double y1) const;
  // Places the point (tests); the episode continues from there.
  void set_position(double x, double y);
  double x() const { return x_; }
  double y() const { return y_; }

 private:
  void scene(std::vector<siglab_scene_shape>& out) const;
  struct State {
    uint32_t magic;  // kStateMagic
    double x, y;
    uint32_t steps;
    uint8_t started, done;
    sdk::Rng rng;
  };
  void observe(std::span<float> obs) const;

  uint32_t horizon_;
  double noise_std_;
  odekit::World world_;  // holds the two wall geoms; never stepped
  dGeomID walls_[2];
  sdk::Rng rng_;
  double x_ = 0.0, y_ = 0.0;
  uint32_t steps_ = 0;
  bool started_ = false, done_ = false;
  odekit::SceneExtension scene_{[this](std::vector<siglab_scene_shape>& out) { scene(out); }};
};

}  // namespace siglab::envs
