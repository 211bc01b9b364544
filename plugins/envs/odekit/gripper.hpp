// odekit: a position-controlled parallel gripper.
//
// The palm is a light dynamic body without gravity, driven by a velocity motor on the world axes
// with a force limit (an LMotor): every substep it is commanded the velocity that lands it on the
// commanded point, capped at `palm_max_speed` per axis, and it gets there exactly unless
// something resists with more than `palm_force`. It does not turn (a large rotational inertia,
// and drive() sets it upright each substep). A kinematic palm (the first version) could not be
// stopped: it crushed blocks into walls and each other by centimetres and ejected them at several
// times its own speed.
//
// The two fingers are thin boxes either side of the palm along x, their long side along -y (the
// approach direction). With movable fingers each finger is a dynamic body on a slider joint
// attached as (finger, palm), so the slider position is the finger's closing travel (0 = fully
// open), driven by a velocity motor with a force limit: the squeeze force is bounded and a finger
// yields when pushed harder. With fixed fingers (a pusher)
// the fingers are geoms on the palm itself. Gripper geoms collide only with kObject geoms.
#pragma once

#include "odekit/bodies.hpp"
#include "odekit/state.hpp"

namespace odekit {

struct GripperParams {
  Vec3 start{0, 0, 0};               // palm position at reset, world frame [m]
  Vec3 finger_size{0.01, 0.1, 0.04}; // each finger box: thickness (x), length (y), height (z) [m]
  double finger_offset_y = 0.0;      // finger centres relative to the palm along y [m]
  double finger_offset_z = 0.0;      // and along z [m]
  double open_gap = 0.05;            // inner jaw width when fully open [m]
  double travel = 0.02;              // closing travel of each finger [m]
  bool movable_fingers = true;       // false: fingers rigidly fixed to the palm
  double finger_mass = 0.05;         // [kg]
  double finger_force = 20.0;        // slider motor force limit per finger [N]
  double finger_gain = 20.0;         // finger speed command = gain * (target - travel) [1/s]
  double finger_max_speed = 0.2;     // [m/s]
  double mu = 1.0;                   // finger friction
  double palm_mass = 0.05;           // [kg]; the palm has no geom of its own
  double palm_force = 30.0;          // force limit of the palm's motor on each world axis [N]
  double palm_max_speed = 0.5;       // cap on the palm's commanded speed per axis [m/s]
};

// Speed command of a position-servoed slider: gain * (target - position), clipped to +-max_speed.
double servo_speed(double target, double position, double gain, double max_speed);

class Gripper {
 public:
  Gripper(World& world, const GripperParams& params);

  // Finger closing target [m], clipped to [0, travel]. Kept until changed.
  void set_finger_target(double travel);
  // Prepares one substep of length dt: palm motor velocity so that it reaches palm_target at the
  // end of the substep (capped at palm_max_speed), the palm set upright, finger motor speeds
  // toward the finger target. Then call World::step(dt).
  void drive(const Vec3& palm_target, double dt);

  const GripperParams& params() const { return params_; }
  Vec3 palm() const { return position(palm_); }
  // Palm position relative to its start.
  Vec3 palm_offset() const;
  // Closing travel of finger i (0 or 1) [m]; 0 for fixed fingers.
  double finger(int i) const;
  // Inner distance between the fingers [m].
  double jaw_width() const { return params_.open_gap - finger(0) - finger(1); }
  // Centre of the jaw (between the fingers' centres), world frame.
  Vec3 jaw_centre() const;
  dBodyID palm_body() const { return palm_; }
  dBodyID finger_body(int i) const { return fingers_[i]; }
  bool finite() const;
  double finger_target() const { return finger_target_; }
  // Checkpoints: the palm's and fingers' dynamic state and the finger target. load expects a
  // gripper built with the same params (the slider joints measure travel from the build pose).
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  GripperParams params_;
  dBodyID palm_ = nullptr;
  dJointID palm_motor_ = nullptr;  // LMotor on the world x, y, z axes
  dBodyID fingers_[2] = {nullptr, nullptr};  // null for fixed fingers
  dJointID sliders_[2] = {nullptr, nullptr};
  double finger_target_ = 0.0;
};

}  // namespace odekit
