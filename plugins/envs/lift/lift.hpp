// Lift: pick a small cube up off the table with the 7-DOF Panda arm (robosuite's Lift as MCAC
// used it, spec/tasks.md; rebuilt on ODE, deviations in docs/tasks.md).
#pragma once

#include <odekit/arm_task.hpp>
#include <odekit/scene.hpp>

#include <siglab/sdk/components.hpp>
#include <siglab/sdk/random.hpp>

#include <memory>

namespace siglab::envs {

class Lift final : public sdk::Env {
 public:
  static constexpr const char* name = "lift";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description =
      "Lift a cube with a 7-DOF Panda arm (robosuite Lift) on ODE: obs 42, act 7, horizon 50, rewards {-1,0}";
  static constexpr const char* config_schema = odekit::kArmTaskConfigSchema;

  // Geometry [m], world frame: table centre at (0, 0), top at z = 0.8, the arm at -x facing +x.
  static constexpr double kTableTop = 0.8, kTableSize = 0.8;
  static constexpr double kHalfLo = 0.020, kHalfHi = 0.022;  // cube half-size, per axis
  static constexpr double kPlace = 0.03;                     // cube within +-kPlace of the centre
  static constexpr double kDensity = 1000.0, kCubeMu = 1.0;  // [kg/m^3]
  static constexpr double kLiftSuccess = 0.04;               // cube centre above the table top
  static constexpr double kStartHeight = 0.2;                // TCP above the table at the start

  explicit Lift(const sdk::Context& ctx);
  ~Lift() override;

  sdk::EnvSpec spec() const override;
  void reset(uint64_t seed, std::span<float> obs) override;
  sdk::StepResult step(std::span<const float> act, std::span<float> next_obs) override;
  // Scripted: above the cube with the jaw turned to its faces, open; descend; close; lift.
  void demo_act(std::span<float> act) override;
  const void* extension(const char* id) const override { return scene_.get(id); }
  std::vector<uint8_t> save_state() const override;
  void load_state(std::span<const uint8_t> bytes) override;

  // For tests: the scene after reset.
  odekit::World& world() { return *world_; }
  odekit::Arm& arm() { return *arm_; }
  const odekit::Box& cube() const { return cube_; }
  const odekit::Vec3& cube_half() const { return half_; }
  const odekit::ArmTaskConfig& config() const { return config_; }
  static const odekit::Workspace& workspace();

 private:
  void build_scene(const odekit::panda::Joints& q, const odekit::Vec3& cube_pos, double yaw);
  void observe(std::span<float> obs) const;
  void require_running(const char* what) const;
  void scene(std::vector<siglab_scene_shape>& out) const;

  sdk::Host host_;
  odekit::ArmTaskConfig config_;
  odekit::WorldParams world_params_;
  sdk::Rng rng_;
  std::unique_ptr<odekit::World> world_;
  std::unique_ptr<odekit::Arm> arm_;
  odekit::Box cube_{};
  odekit::Vec3 half_{};  // cube half-sizes [m]
  uint32_t steps_ = 0;
  bool done_ = false;
  odekit::SceneExtension scene_{[this](std::vector<siglab_scene_shape>& out) { scene(out); }};
};

}  // namespace siglab::envs
