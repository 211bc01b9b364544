// odekit: a 7-DOF Panda arm with a parallel gripper, simulated in ODE.
//
// Seven dynamic link bodies, each with its frame on the DH frame of its joint, chained by hinge
// joints (the first to the static world at the base); the hinges' velocity motors (force limit
// joint_torque) follow the Cartesian controller's joint velocities every substep. The hand is a
// box geom on link 7; two finger pads are dynamic bodies on slider joints to link 7, each
// opening 0..0.04 m from the centre line along the hand's y, driven by a force-limited velocity
// motor. Only the hand and the pads collide (with kObject geoms, and with static geoms that
// accept kGripper, such as Lift's table): the other links are drawn, not simulated as obstacles.
// Link gravity is off, as robosuite's operational-space controller compensates gravity; the
// fingers and payload keep theirs.
//
// The base frame is translated (not rotated) from the world: world = base + base-frame vector.
#pragma once

#include "odekit/arm_controller.hpp"
#include "odekit/bodies.hpp"
#include "odekit/state.hpp"

#include <span>

namespace odekit {

// A body's pose as an Eigen transform, and setting one (at rest: velocities zeroed).
Eigen::Isometry3d body_pose(dBodyID body);
void set_body_pose(dBodyID body, const Eigen::Isometry3d& pose);

struct ArmParams {
  Vec3 base{0, 0, 0};            // base frame origin, world frame [m]
  double link_mass = 1.0;        // each link [kg] (with link gravity off it only sets inertia)
  double joint_torque = 300.0;   // hinge motor limit [N m]
  double finger_mass = 0.05;     // [kg]
  double finger_force = 20.0;    // slider motor limit per finger [N]
  double finger_gain = 20.0;     // finger speed = gain * (target - opening) [1/s]
  double finger_max_speed = 0.2; // [m/s]
  Vec3 pad_size{0.02, 0.01, 0.04};  // each pad: width (hand x), thickness (hand y), length (hand z) [m]
  double mu = 1.0;               // hand and pad friction
  ArmControllerParams control;
};

class Arm {
 public:
  static constexpr int kProprioDim = 32;

  // Builds the arm at joint angles q and finger opening `opening` (each finger, m).
  Arm(World& world, const ArmParams& params, const panda::Joints& q, double opening);

  // The TCP pose target, world frame.
  void set_target(const Eigen::Isometry3d& target) { target_ = target; }
  const Eigen::Isometry3d& target() const { return target_; }
  // Gripper command in [-1, 1]: -1 fully open (0.04 m per finger), +1 closed.
  void set_gripper(double command);
  // Prepares one substep: joint motor speeds from the controller, finger motor speeds. Then
  // call World::step(dt), then hold_limits().
  void drive(double dt);
  // After a physics step: every joint back within its range and speed limit, every finger
  // within its travel (stops.hpp: contacts can push them past in one step).
  void hold_limits();

  panda::Joints q() const;
  panda::Joints qd() const;
  // TCP pose from the joint angles, world frame.
  Eigen::Isometry3d tcp() const;
  // Opening of finger i from the centre line [m] and its rate [m/s].
  double finger(int i) const;
  double finger_rate(int i) const;
  double jaw_width() const { return finger(0) + finger(1); }
  const ArmParams& params() const { return params_; }
  Eigen::Vector3d base() const { return {params_.base[0], params_.base[1], params_.base[2]}; }
  dBodyID link(int i) const { return links_[i]; }
  dBodyID finger_body(int i) const { return fingers_[i]; }
  dGeomID hand_geom() const { return hand_; }
  dGeomID pad_geom(int i) const { return dBodyGetFirstGeom(fingers_[i]); }
  // True if both pads touch geom g (a grasp, not a push or a toss).
  bool pads_touch(dGeomID g) const;
  bool finite() const;
  // Moves every body to joint angles q and finger opening `opening`, at rest (reset, tests).
  void place(const panda::Joints& q, double opening);

  // The spec's proprio observation: cos q (7), sin q (7), qd (7), TCP position (3), TCP
  // quaternion (x, y, z, w) (4), finger openings (2), finger rates (2). out.size() == 32.
  void write_proprio(std::span<float> out) const;

  // Checkpoints: the bodies' state, the targets. load expects an arm built with the same params.
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  ArmParams params_;
  dBodyID links_[panda::kDof] = {};
  dJointID hinges_[panda::kDof] = {};
  double reference_[panda::kDof] = {};  // joint angle at which each hinge reads 0
  dBodyID fingers_[2] = {};
  dJointID sliders_[2] = {};
  dGeomID hand_ = nullptr;
  panda::Joints rest_;
  Eigen::Isometry3d target_ = Eigen::Isometry3d::Identity();
  double finger_target_ = 0.0;
};

}  // namespace odekit
