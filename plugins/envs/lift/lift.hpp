// Lift: pick a small cube up off the table with the 7-DOF Panda arm (robosuite's Lift as MCAC
// used it, docs/tasks.md; rebuilt on ODE, deviations in docs/tasks.md).
#pragma once

#include <odekit/arm_env.hpp>

namespace siglab::envs {

class Lift final : public odekit::ArmEnv {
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

  explicit Lift(const sdk::Context& ctx) : ArmEnv(ctx, name, 42) {}

  // Scripted: above the cube with the jaw turned to its faces, open; descend; close; lift.
  void demo_act(std::span<float> act) override;
  std::vector<uint8_t> save_state() const override;
  void load_state(std::span<const uint8_t> bytes) override;

  const odekit::Box& cube() const { return cube_; }
  const odekit::Vec3& cube_half() const { return half_; }
  static const odekit::Workspace& lift_workspace();

 private:
  void build(const odekit::panda::Joints& q) override;
  void observe(std::span<float> obs) const override;
  bool success() const override;
  bool objects_finite() const override { return odekit::finite_state(cube_.body); }
  const odekit::Workspace& workspace() const override { return lift_workspace(); }
  void bound_object_obs(sdk::EnvSpec& s) const override;
  void build_scene(const odekit::panda::Joints& q, const odekit::Vec3& cube_pos, double yaw);

  odekit::Box cube_{};
  odekit::Vec3 half_{};  // cube half-sizes [m]
};

}  // namespace siglab::envs
