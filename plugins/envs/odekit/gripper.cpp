#include "odekit/gripper.hpp"

#include <algorithm>

namespace odekit {

namespace {

constexpr int kVel[3] = {dParamVel, dParamVel2, dParamVel3};
constexpr int kFMax[3] = {dParamFMax, dParamFMax2, dParamFMax3};
constexpr int kCFM[3] = {dParamCFM, dParamCFM2, dParamCFM3};
// The palm's rotational inertia [kg m^2]: contact torques (at most palm_force on a lever of tens
// of cm) turn it by well under a microradian per substep, and drive() puts it back upright.
// (An AMotor holding the orientation instead made dWorldStep's LCP fail hundreds of times per
// 10,000 steps.)
constexpr double kPalmInertia = 1e3;

}  // namespace

Gripper::Gripper(World& world, const GripperParams& p) : params_(p) {
  palm_ = world.create_body();
  dMass pm;
  dMassSetParameters(&pm, p.palm_mass, 0, 0, 0, kPalmInertia, kPalmInertia, kPalmInertia, 0, 0, 0);
  dBodySetMass(palm_, &pm);
  dBodySetGravityMode(palm_, 0);  // carried by its motor: a held position, not a falling body
  dBodySetPosition(palm_, p.start[0], p.start[1], p.start[2]);
  palm_motor_ = dJointCreateLMotor(world.id(), nullptr);
  dJointAttach(palm_motor_, palm_, nullptr);
  dJointSetLMotorNumAxes(palm_motor_, 3);
  for (int a = 0; a < 3; ++a) {
    dJointSetLMotorAxis(palm_motor_, a, 0, a == 0 ? 1.0 : 0.0, a == 1 ? 1.0 : 0.0, a == 2 ? 1.0 : 0.0);
    dJointSetLMotorParam(palm_motor_, kFMax[a], p.palm_force);
    dJointSetLMotorParam(palm_motor_, kVel[a], 0.0);
    // No softness on the drive: a free palm lands exactly on its target (the world's CFM would
    // let the fingers' weight sag it by a few um per substep). Contacts keep theirs.
    dJointSetLMotorParam(palm_motor_, kCFM[a], 0.0);
  }
  const Vec3& fs = p.finger_size;
  const double half_offset_x = 0.5 * (p.open_gap + fs[0]);
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? -1.0 : 1.0;  // finger 0 on -x, finger 1 on +x
    const Vec3 rel{side * half_offset_x, p.finger_offset_y, p.finger_offset_z};
    dGeomID g = dCreateBox(world.space(), fs[0], fs[1], fs[2]);
    world.register_geom(g, kGripper, kObject, p.mu);
    if (!p.movable_fingers) {
      dGeomSetBody(g, palm_);
      dGeomSetOffsetPosition(g, rel[0], rel[1], rel[2]);
      continue;
    }
    dBodyID f = world.create_body();
    dMass m;
    dMassSetBoxTotal(&m, p.finger_mass, fs[0], fs[1], fs[2]);
    dBodySetMass(f, &m);
    dBodySetPosition(f, p.start[0] + rel[0], p.start[1] + rel[1], p.start[2] + rel[2]);
    dGeomSetBody(g, f);
    // Attached as (finger, palm) so the position, (finger - palm) . axis, grows as it closes.
    dJointID s = dJointCreateSlider(world.id(), nullptr);
    dJointAttach(s, f, palm_);
    dJointSetSliderAxis(s, -side, 0, 0);
    dJointSetSliderParam(s, dParamLoStop, 0.0);
    dJointSetSliderParam(s, dParamHiStop, p.travel);
    dJointSetSliderParam(s, dParamFMax, p.finger_force);
    dJointSetSliderParam(s, dParamVel, 0.0);
    fingers_[i] = f;
    sliders_[i] = s;
  }
}

double servo_speed(double target, double position, double gain, double max_speed) {
  return std::clamp(gain * (target - position), -max_speed, max_speed);
}

void Gripper::set_finger_target(double travel) { finger_target_ = std::clamp(travel, 0.0, params_.travel); }

void Gripper::drive(const Vec3& target, double dt) {
  const dReal* p = dBodyGetPosition(palm_);
  for (int a = 0; a < 3; ++a)
    dJointSetLMotorParam(palm_motor_, kVel[a],
                         std::clamp((target[a] - p[a]) / dt, -params_.palm_max_speed, params_.palm_max_speed));
  // The palm does not turn: undo what contact torques did in the last substep.
  const dQuaternion upright = {1, 0, 0, 0};
  dBodySetQuaternion(palm_, upright);
  dBodySetAngularVel(palm_, 0, 0, 0);
  for (int i = 0; i < 2; ++i) {
    if (!sliders_[i]) continue;
    dJointSetSliderParam(sliders_[i], dParamVel,
                         servo_speed(finger_target_, finger(i), params_.finger_gain, params_.finger_max_speed));
  }
}

Vec3 Gripper::palm_offset() const {
  const Vec3 p = palm();
  return {p[0] - params_.start[0], p[1] - params_.start[1], p[2] - params_.start[2]};
}

double Gripper::finger(int i) const { return sliders_[i] ? dJointGetSliderPosition(sliders_[i]) : 0.0; }

Vec3 Gripper::jaw_centre() const {
  const Vec3 p = palm();
  return {p[0], p[1] + params_.finger_offset_y, p[2] + params_.finger_offset_z};
}

bool Gripper::finite() const {
  if (!finite_state(palm_)) return false;
  for (dBodyID f : fingers_)
    if (f && !finite_state(f)) return false;
  return true;
}

void Gripper::save(StateWriter& out) const {
  out.put(body_state(palm_));
  for (dBodyID f : fingers_)
    if (f) out.put(body_state(f));
  out.put(finger_target_);
}

void Gripper::load(StateReader& in) {
  set_body_state(palm_, in.get<BodyState>());
  for (dBodyID f : fingers_)
    if (f) set_body_state(f, in.get<BodyState>());
  set_finger_target(in.get<double>());
}

}  // namespace odekit
