#include "odekit/gripper.hpp"

#include <algorithm>

namespace odekit {

Gripper::Gripper(World& world, const GripperParams& p) : params_(p) {
  palm_ = dBodyCreate(world.id());
  dBodySetKinematic(palm_);
  dBodySetPosition(palm_, p.start[0], p.start[1], p.start[2]);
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
    dBodyID f = dBodyCreate(world.id());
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

void Gripper::set_finger_target(double travel) { finger_target_ = std::clamp(travel, 0.0, params_.travel); }

void Gripper::drive(const Vec3& target, double dt) {
  const dReal* p = dBodyGetPosition(palm_);
  dBodySetLinearVel(palm_, (target[0] - p[0]) / dt, (target[1] - p[1]) / dt, (target[2] - p[2]) / dt);
  dBodySetAngularVel(palm_, 0, 0, 0);
  for (int i = 0; i < 2; ++i) {
    if (!sliders_[i]) continue;
    const double v = std::clamp(params_.finger_gain * (finger_target_ - finger(i)), -params_.finger_max_speed,
                                params_.finger_max_speed);
    dJointSetSliderParam(sliders_[i], dParamVel, v);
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

}  // namespace odekit
