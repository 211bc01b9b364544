// Door: turn a latched lever handle down and pull the door open with the 7-DOF Panda arm
// (robosuite's Door with use_latch as MCAC used it, docs/tasks.md; rebuilt on ODE, deviations in
// docs/tasks.md).
//
// Door frame D: origin on the hinge line at the lever pivot's height, x along the door's width
// (the free edge at -x), y the door's normal (the arm's side at -y), z up. The door swings on a
// vertical hinge toward the arm (positive hinge angle); the lever, on a bracket 6 cm in front of
// the panel, turns down about D's y (positive handle angle). The latch holds the hinge shut while
// the handle is turned less than kUnlatch and the door is closed; a spring turns the handle back
// up when it is let go, so the door opens only while the handle is held down.
#pragma once

#include <odekit/arm_env.hpp>

namespace siglab::envs {

class Door final : public odekit::ArmEnv {
 public:
  static constexpr const char* name = "door";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description =
      "Unlatch and pull open a door with a 7-DOF Panda arm (robosuite Door) on ODE: obs 46, act 7, horizon 50, rewards {-1,0}";
  static constexpr const char* config_schema = odekit::kArmTaskConfigSchema;

  static constexpr double kWidth = 0.24, kThick = 0.02, kHeight = 0.3;  // panel [m]
  static constexpr double kPivotX = -0.20;    // lever pivot along D's x [m]
  static constexpr double kStandoff = 0.06;   // lever centre in front of the panel's face [m]
  static constexpr double kLever = 0.11, kLeverThick = 0.02;
  static constexpr double kPanelTop = -0.04;  // panel top below the pivot [m]
  static constexpr double kDoorMass = 2.0, kHandleMass = 0.1;  // [kg]
  static constexpr double kDamping = 0.1;     // hinge damping [N m s/rad]
  static constexpr double kHandleTorque = 0.3;  // the handle's return spring: torque limit [N m]
  static constexpr double kHandleReturn = 5.0;  // and return speed per radian turned [1/s]
  static constexpr double kHingeMax = 1.6, kHandleMax = 1.0;  // upper stops [rad] (lower: 0)
  static constexpr double kUnlatch = 0.35;    // handle angle that frees the latch [rad]
  static constexpr double kSuccess = 0.3;     // hinge angle of success [rad]
  static constexpr double kOffset = 0.01, kYawJitter = 0.25;  // placement noise [m], [rad] (full width)
  static constexpr std::array<double, 3> kHinge{0.24, 0.26, 0.93};  // nominal hinge point, world [m]

  explicit Door(const sdk::Context& ctx) : ArmEnv(ctx, name, 46) {}

  // Scripted: grasp the lever near its end, turn it down, pull the door along the hinge's arc.
  void demo_act(std::span<float> act) override;
  std::vector<uint8_t> save_state() const override;
  void load_state(std::span<const uint8_t> bytes) override;

  double hinge_angle() const { return dJointGetHingeAngle(hinge_); }
  double handle_angle() const { return dJointGetHingeAngle(handle_joint_); }
  bool latched() const;
  dBodyID door_body() const { return door_; }
  dBodyID handle_body() const { return handle_; }
  // The lever point the demonstrator grasps, world frame.
  Eigen::Vector3d grasp_point() const;
  static const odekit::Workspace& door_workspace();

 private:
  void build(const odekit::panda::Joints& q) override;
  void observe(std::span<float> obs) const override;
  bool success() const override { return hinge_angle() > kSuccess; }
  bool objects_finite() const override;
  void before_substep() override;
  void after_substep() override;
  const odekit::Workspace& workspace() const override { return door_workspace(); }
  void bound_object_obs(sdk::EnvSpec& s) const override;
  void build_scene(const odekit::panda::Joints& q, const odekit::Vec3& offset, double yaw);
  // The hand's orientation for holding the lever at handle angle phi with the door at theta.
  Eigen::Quaterniond grip_orientation(double theta, double phi) const;

  double yaw_ = 0.0;  // the door's placement yaw [rad]
  Eigen::Vector3d hinge_point_ = Eigen::Vector3d::Zero();
  dBodyID door_ = nullptr, handle_ = nullptr;
  dJointID hinge_ = nullptr, handle_joint_ = nullptr;
  dGeomID lever_ = nullptr;
};

}  // namespace siglab::envs
