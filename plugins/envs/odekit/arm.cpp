#include "odekit/arm.hpp"

#include "odekit/gripper.hpp"
#include "odekit/scene.hpp"
#include "odekit/stops.hpp"

#include <algorithm>
#include <cmath>

namespace odekit {
namespace {

constexpr Vec3 kHandBox{0.06, 0.2, 0.06};  // hand housing, hand frame [m]
constexpr double kHandBoxZ = 0.035;        // its centre along the hand's z
constexpr double kLinkThickness = 0.08;    // drawn link boxes [m]

void set_geom_offset(dGeomID g, const Eigen::Isometry3d& t) {
  const Eigen::Vector3d p = t.translation();
  const Eigen::Quaterniond q(t.linear());
  const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dGeomSetOffsetPosition(g, p.x(), p.y(), p.z());
  dGeomSetOffsetQuaternion(g, dq);
}

// A box on body b, drawn as part of the robot but colliding with nothing.
void add_link_visual(World& world, dBodyID b, const Vec3& size, const Eigen::Isometry3d& offset) {
  dGeomID g = dCreateBox(world.space(), size[0], size[1], size[2]);
  dGeomSetBody(g, b);
  set_geom_offset(g, offset);
  world.register_geom(g, 0, 0, 1.0);
  World::set_role(g, SIGLAB_SCENE_ROLE_ROBOT);
}

// Link i's box spans from its frame origin to the next frame's origin (the flange for link 7):
// that offset, RotX(alpha) * (a, 0, d) of the next joint, does not depend on the joint angle.
Eigen::Vector3d link_span(int i) {
  if (i + 1 == panda::kDof) return {0, 0, panda::kFlange};
  const panda::Dh& n = panda::kDh[i + 1];
  return {n.a, -std::sin(n.alpha) * n.d, std::cos(n.alpha) * n.d};
}

// Pad i (0: +y, 1: -y of the hand) at the given opening, in the hand frame.
Eigen::Isometry3d pad_in_hand(int i, double opening, double thickness) {
  const double side = i == 0 ? 1.0 : -1.0;
  return Eigen::Isometry3d(Eigen::Translation3d(0, side * (opening + 0.5 * thickness), panda::kTcp));
}

}  // namespace

Eigen::Isometry3d body_pose(dBodyID body) {
  const dReal* p = dBodyGetPosition(body);
  const dReal* q = dBodyGetQuaternion(body);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p[0], p[1], p[2]));
  t.rotate(Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
  return t;
}

void set_body_pose(dBodyID body, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Quaterniond q(pose.linear());
  dBodySetPosition(body, p.x(), p.y(), p.z());
  const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(body, dq);
  dBodySetLinearVel(body, 0, 0, 0);
  dBodySetAngularVel(body, 0, 0, 0);
}

Arm::Arm(World& world, const ArmParams& params, const panda::Joints& q, double opening) : params_(params) {
  for (int i = 0; i < panda::kDof; ++i) rest_[i] = panda::kStart[i];
  // The hinges are built at mid-range, where they read 0: every joint then reads within
  // (-pi, pi) of its reference over its whole range (joint 6 reaches 3.75 rad).
  panda::Joints mid;
  for (int i = 0; i < panda::kDof; ++i) mid[i] = reference_[i] = 0.5 * (panda::kLower[i] + panda::kUpper[i]);
  const Eigen::Translation3d base(params.base[0], params.base[1], params.base[2]);
  const panda::Frames f = panda::forward(mid);
  for (int i = 0; i < panda::kDof; ++i) {
    dBodyID b = dBodyCreate(world.id());
    dMass m;
    dMassSetSphereTotal(&m, params.link_mass, 0.06);
    dBodySetMass(b, &m);
    dBodySetGravityMode(b, 0);
    const Eigen::Isometry3d t = base * f[i];
    set_body_pose(b, t);
    dJointID h = dJointCreateHinge(world.id(), nullptr);
    dJointAttach(h, b, i ? links_[i - 1] : nullptr);
    const Eigen::Vector3d o = t.translation(), z = t.linear().col(2);
    dJointSetHingeAnchor(h, o.x(), o.y(), o.z());
    dJointSetHingeAxis(h, z.x(), z.y(), z.z());
    dJointSetHingeParam(h, dParamLoStop, panda::kLower[i] - reference_[i]);
    dJointSetHingeParam(h, dParamHiStop, panda::kUpper[i] - reference_[i]);
    dJointSetHingeParam(h, dParamFMax, params.joint_torque);
    links_[i] = b;
    hinges_[i] = h;
    const Eigen::Vector3d span = link_span(i);
    const double len = span.norm();
    Eigen::Isometry3d box = Eigen::Isometry3d::Identity();
    box.translate(0.5 * span);
    if (len > 1e-9) box.rotate(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), span));
    add_link_visual(world, b, {len + kLinkThickness, kLinkThickness, kLinkThickness}, box);
  }
  world.add_visual(box_shape(SIGLAB_SCENE_ROLE_ROBOT, {0.2, 0.2, params.base[2]},
                             {params.base[0], params.base[1], 0.5 * params.base[2]}));
  // The hand: a collision box on link 7.
  const Eigen::Isometry3d hand7 = f[6].inverse() * f[7];
  hand_ = dCreateBox(world.space(), kHandBox[0], kHandBox[1], kHandBox[2]);
  dGeomSetBody(hand_, links_[6]);
  set_geom_offset(hand_, hand7 * Eigen::Translation3d(0, 0, kHandBoxZ));
  world.register_geom(hand_, kGripper, kObject | kStatic, params.mu);
  // Pads built closed (opening 0), so each slider reads the finger's opening; attached as
  // (finger, link 7) with the axis pointing outward: position (finger - link) . axis grows as it opens.
  const Vec3& ps = params.pad_size;
  for (int i = 0; i < 2; ++i) {
    dBodyID b = dBodyCreate(world.id());
    dMass m;
    dMassSetBoxTotal(&m, params.finger_mass, ps[0], ps[1], ps[2]);
    dBodySetMass(b, &m);
    set_body_pose(b, base * f[7] * pad_in_hand(i, 0.0, ps[1]));
    dGeomID g = dCreateBox(world.space(), ps[0], ps[1], ps[2]);
    dGeomSetBody(g, b);
    world.register_geom(g, kGripper, kObject | kStatic, params.mu);
    dJointID s = dJointCreateSlider(world.id(), nullptr);
    dJointAttach(s, b, links_[6]);
    const Eigen::Vector3d y = (i == 0 ? 1.0 : -1.0) * f[7].linear().col(1);
    dJointSetSliderAxis(s, y.x(), y.y(), y.z());
    dJointSetSliderParam(s, dParamLoStop, 0.0);
    dJointSetSliderParam(s, dParamHiStop, panda::kFingerTravel);
    dJointSetSliderParam(s, dParamFMax, params.finger_force);
    fingers_[i] = b;
    sliders_[i] = s;
  }
  place(q, opening);
}

void Arm::place(const panda::Joints& q, double opening) {
  const Eigen::Translation3d base(params_.base[0], params_.base[1], params_.base[2]);
  const panda::Frames f = panda::forward(q);
  for (int i = 0; i < panda::kDof; ++i) set_body_pose(links_[i], base * f[i]);
  for (int i = 0; i < 2; ++i) set_body_pose(fingers_[i], base * f[7] * pad_in_hand(i, opening, params_.pad_size[1]));
  finger_target_ = opening;
  target_ = base * f[8];
}

void Arm::set_gripper(double command) {
  finger_target_ = panda::kFingerTravel * 0.5 * (1.0 - std::clamp(command, -1.0, 1.0));
}

void Arm::drive(double dt) {
  const Eigen::Isometry3d target_base = Eigen::Translation3d(-base()) * target_;
  const panda::Joints qd = arm_joint_velocities(params_.control, q(), target_base, rest_, dt);
  for (int i = 0; i < panda::kDof; ++i) dJointSetHingeParam(hinges_[i], dParamVel, qd[i]);
  for (int i = 0; i < 2; ++i)
    dJointSetSliderParam(sliders_[i], dParamVel,
                         servo_speed(finger_target_, finger(i), params_.finger_gain, params_.finger_max_speed));
}

void Arm::hold_limits() {
  // Joint i carries links i.. 7 and the pads; a correction of joint i leaves the later joints'
  // angles and rates as they were.
  dBodyID chain[panda::kDof + 2];
  for (int i = 0; i < panda::kDof; ++i) chain[i] = links_[i];
  chain[panda::kDof] = fingers_[0];
  chain[panda::kDof + 1] = fingers_[1];
  for (int i = 0; i < panda::kDof; ++i) {
    const std::span<const dBodyID> distal(chain + i, chain + panda::kDof + 2);
    hold_hinge(hinges_[i], panda::kLower[i] - reference_[i], panda::kUpper[i] - reference_[i], distal.subspan(1));
    const double v = dJointGetHingeAngleRate(hinges_[i]), cap = panda::kMaxSpeed[i];
    if (std::abs(v) <= cap) continue;
    dVector3 a, p;
    dJointGetHingeAxis(hinges_[i], a);
    dJointGetHingeAnchor(hinges_[i], p);
    add_turn_rate(distal, {a[0], a[1], a[2]}, {p[0], p[1], p[2]}, std::clamp(v, -cap, cap) - v);
  }
  for (dJointID s : sliders_) hold_slider(s, 0.0, panda::kFingerTravel);
}

panda::Joints Arm::q() const {
  panda::Joints q;
  for (int i = 0; i < panda::kDof; ++i) q[i] = reference_[i] + dJointGetHingeAngle(hinges_[i]);
  return q;
}

panda::Joints Arm::qd() const {
  panda::Joints v;
  for (int i = 0; i < panda::kDof; ++i) v[i] = dJointGetHingeAngleRate(hinges_[i]);
  return v;
}

Eigen::Isometry3d Arm::tcp() const { return Eigen::Translation3d(base()) * panda::tcp(q()); }

double Arm::finger(int i) const { return dJointGetSliderPosition(sliders_[i]); }
double Arm::finger_rate(int i) const { return dJointGetSliderPositionRate(sliders_[i]); }

bool Arm::pads_touch(dGeomID g) const {
  dContactGeom c[1];
  for (int i = 0; i < 2; ++i)
    if (dCollide(pad_geom(i), g, 1, c, sizeof(dContactGeom)) == 0) return false;
  return true;
}

bool Arm::finite() const {
  for (dBodyID b : links_)
    if (!finite_state(b)) return false;
  return finite_state(fingers_[0]) && finite_state(fingers_[1]);
}

void Arm::write_proprio(std::span<float> out) const {
  const panda::Joints q = this->q(), v = qd();
  for (int i = 0; i < panda::kDof; ++i) {
    out[i] = static_cast<float>(std::cos(q[i]));
    out[7 + i] = static_cast<float>(std::sin(q[i]));
    out[14 + i] = static_cast<float>(v[i]);
  }
  const Eigen::Isometry3d t = tcp();
  Eigen::Quaterniond r(t.linear());
  if (r.w() < 0) r.coeffs() = -r.coeffs();  // one sign for each orientation
  for (int i = 0; i < 3; ++i) out[21 + i] = static_cast<float>(t.translation()[i]);
  for (int i = 0; i < 4; ++i) out[24 + i] = static_cast<float>(r.coeffs()[i]);  // Eigen stores x, y, z, w
  for (int i = 0; i < 2; ++i) {
    out[28 + i] = static_cast<float>(finger(i));
    out[30 + i] = static_cast<float>(finger_rate(i));
  }
}

void Arm::save(StateWriter& out) const {
  for (dBodyID b : links_) out.put(body_state(b));
  for (dBodyID b : fingers_) out.put(body_state(b));
  std::array<double, 16> m;
  Eigen::Map<Eigen::Matrix4d>(m.data()) = target_.matrix();
  out.put(m);
  out.put(finger_target_);
}

void Arm::load(StateReader& in) {
  for (dBodyID b : links_) set_body_state(b, in.get<BodyState>());
  for (dBodyID b : fingers_) set_body_state(b, in.get<BodyState>());
  const auto m = in.get<std::array<double, 16>>();
  target_.matrix() = Eigen::Map<const Eigen::Matrix4d>(m.data());
  finger_target_ = in.get<double>();
}

}  // namespace odekit
