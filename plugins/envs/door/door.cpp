#include "door.hpp"

#include <odekit/state.hpp>
#include <odekit/stops.hpp>

#include <algorithm>
#include <cmath>

namespace siglab::envs {
namespace {

// The TCP target stays in front of the door (y below its face), within the arm's easy reach.
const odekit::Workspace kWorkspace{{-0.3, -0.3, 0.7}, {0.35, 0.25, 1.3}};
constexpr double kLeverY = -(Door::kThick / 2 + Door::kStandoff);  // lever centre along D's y
// Demonstrator: grasp this far along the lever, hover above it first; turn and pull in steps.
constexpr double kGraspAt = 0.075, kHover = 0.06, kAlignTol = 0.008, kTurnTol = 0.08, kReachTol = 0.005;
constexpr double kTurnStep = 0.25, kTurnTo = 0.6, kPullStep = 0.15, kOpenCommand = 0.0;
constexpr double kClosedBelow = 0.02;  // hinge angle under which the latch can hold [rad]

dGeomID add_part(odekit::World& world, dBodyID b, const odekit::Vec3& size, const Eigen::Vector3d& offset,
                 int32_t role) {
  dGeomID g = dCreateBox(world.space(), size[0], size[1], size[2]);
  dGeomSetBody(g, b);
  dGeomSetOffsetPosition(g, offset.x(), offset.y(), offset.z());
  world.register_geom(g, odekit::kObject, odekit::kGripper | odekit::kObject, 1.0);
  odekit::World::set_role(g, role);
  return g;
}

}  // namespace

const odekit::Workspace& Door::door_workspace() { return kWorkspace; }

void Door::build(const odekit::panda::Joints& q) {
  const double dx = rng().uniform(-kOffset, kOffset), dy = rng().uniform(-kOffset, kOffset);
  const double yaw = rng().uniform(-0.5 * kYawJitter, 0.5 * kYawJitter);
  build_scene(q, {dx, dy, 0.0}, yaw);
}

void Door::build_scene(const odekit::panda::Joints& q, const odekit::Vec3& offset, double yaw) {
  arm_.reset();
  make_world();
  yaw_ = yaw;
  hinge_point_ = Eigen::Vector3d(kHinge[0] + offset[0], kHinge[1] + offset[1], kHinge[2] + offset[2]);
  const Eigen::Isometry3d d = Eigen::Translation3d(hinge_point_) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  // The panel body (its origin at the panel's centre) carries the lever's bracket.
  const Eigen::Vector3d panel(-kWidth / 2, 0, kPanelTop - kHeight / 2);
  door_ = dBodyCreate(world_->id());
  dMass m;
  dMassSetBoxTotal(&m, kDoorMass, kWidth, kThick, kHeight);
  dBodySetMass(door_, &m);
  odekit::set_body_pose(door_, d * Eigen::Translation3d(panel));
  add_part(*world_, door_, {kWidth, kThick, kHeight}, Eigen::Vector3d::Zero(), SIGLAB_SCENE_ROLE_OBJECT);
  const double bracket_front = kLeverY + kLeverThick / 2, bracket_back = -kThick / 2;
  const double bracket_bottom = kPanelTop - 0.03, bracket_top = 0.01;
  add_part(*world_, door_, {0.02, bracket_back - bracket_front, bracket_top - bracket_bottom},
           Eigen::Vector3d(kPivotX, 0.5 * (bracket_front + bracket_back), 0.5 * (bracket_bottom + bracket_top)) - panel,
           SIGLAB_SCENE_ROLE_OBJECT);
  // The handle body's origin is the pivot, so gravity does not turn it; the lever points to +x.
  handle_ = dBodyCreate(world_->id());
  dMassSetBoxTotal(&m, kHandleMass, kLever, kLeverThick, kLeverThick);
  dBodySetMass(handle_, &m);
  const Eigen::Isometry3d pivot = d * Eigen::Translation3d(kPivotX, kLeverY, 0);
  odekit::set_body_pose(handle_, pivot);
  lever_ = add_part(*world_, handle_, {kLever, kLeverThick, kLeverThick}, Eigen::Vector3d(kLever / 2, 0, 0),
                    SIGLAB_SCENE_ROLE_TARGET);
  // Hinges: the door on the world (opening toward the arm about +z), the handle on the door
  // (down about D's y). Both angles read 0 as built.
  hinge_ = dJointCreateHinge(world_->id(), nullptr);
  dJointAttach(hinge_, door_, nullptr);
  dJointSetHingeAnchor(hinge_, hinge_point_.x(), hinge_point_.y(), hinge_point_.z());
  dJointSetHingeAxis(hinge_, 0, 0, 1);
  dJointSetHingeParam(hinge_, dParamLoStop, 0.0);
  dJointSetHingeParam(hinge_, dParamHiStop, kHingeMax);
  handle_joint_ = dJointCreateHinge(world_->id(), nullptr);
  dJointAttach(handle_joint_, handle_, door_);
  const Eigen::Vector3d p = pivot.translation(), y = d.linear().col(1);
  dJointSetHingeAnchor(handle_joint_, p.x(), p.y(), p.z());
  dJointSetHingeAxis(handle_joint_, y.x(), y.y(), y.z());
  dJointSetHingeParam(handle_joint_, dParamLoStop, 0.0);
  dJointSetHingeParam(handle_joint_, dParamHiStop, kHandleMax);
  dJointSetHingeParam(handle_joint_, dParamFMax, kHandleTorque);
  // The door frame's post, drawn only.
  world_->add_visual(odekit::box_shape(SIGLAB_SCENE_ROLE_FIXTURE, {0.03, 0.03, kHeight + 0.1},
                                       {hinge_point_.x() + 0.015, hinge_point_.y(), hinge_point_.z() + kPanelTop - kHeight / 2}));
  arm_ = std::make_unique<odekit::Arm>(*world_, arm_params({0, 0, 1.0}), q, odekit::panda::kFingerTravel);
  before_substep();
}

bool Door::latched() const { return handle_angle() < kUnlatch && hinge_angle() < kClosedBelow; }

void Door::before_substep() {
  // The latch is a motor holding the hinge still (a force the arm cannot beat); unlatched, the
  // same motor with zero target speed and a force limit proportional to the speed is the damping.
  dJointSetHingeParam(hinge_, dParamVel, 0.0);
  dJointSetHingeParam(hinge_, dParamFMax,
                      latched() ? 1000.0 : kDamping * std::abs(dJointGetHingeAngleRate(hinge_)));
  // The handle's spring: a force-limited motor turning it back up. On max(phi, 0): at rest the
  // handle sits a hair below its stop at 0, where ODE applies a powered motor's full force as an
  // external torque whenever its speed points away from the stop (the -5 phi of a negative phi
  // would kick the light lever up by ~0.07 rad); a zero speed there presses it onto the stop.
  dJointSetHingeParam(handle_joint_, dParamVel, -kHandleReturn * std::max(handle_angle(), 0.0));
}

void Door::after_substep() {
  // The stops hold under the arm's pushes (odekit/stops.hpp): the door carries the handle.
  const dBodyID carried[] = {handle_};
  odekit::hold_hinge(hinge_, 0.0, kHingeMax, carried);
  odekit::hold_hinge(handle_joint_, 0.0, kHandleMax);
}

bool Door::objects_finite() const { return odekit::finite_state(door_) && odekit::finite_state(handle_); }

Eigen::Vector3d Door::grasp_point() const {
  return odekit::body_pose(handle_) * Eigen::Vector3d(kGraspAt, 0, 0);
}

Eigen::Quaterniond Door::grip_orientation(double theta, double phi) const {
  // Pointing down with the fingers closing along the door's normal, tilted with the lever.
  Eigen::Matrix3d down;
  down << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  const Eigen::Matrix3d door = Eigen::AngleAxisd(yaw_ + theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return Eigen::Quaterniond(door * Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitY()) * down);
}

void Door::demo_act(std::span<float> act) {
  require_running("demo_act");
  const double theta = hinge_angle(), phi = handle_angle();
  const Eigen::Vector3d g = grasp_point();
  const Eigen::Isometry3d tcp = arm_->tcp();
  const Eigen::Vector3d off = g - tcp.translation();
  const bool held = arm_->jaw_width() < kLeverThick + 0.004 && off.norm() < 0.02;
  const Eigen::Quaterniond grip = grip_orientation(theta, phi);
  const double turn = Eigen::Quaterniond(tcp.linear()).angularDistance(grip);
  if (held && (theta > kClosedBelow || phi > kUnlatch + 0.05)) {
    // Pull: the grasp point a little further along its arc about the hinge.
    const Eigen::AngleAxisd swing(kPullStep, Eigen::Vector3d::UnitZ());
    odekit::act_toward(*arm_, hinge_point_ + swing * (g - hinge_point_), grip_orientation(theta + kPullStep, phi), 1.0, act);
  } else if (held) {
    // Turn: the grasp point a little further down its circle about the pivot.
    const double next = std::min(phi + kTurnStep, kTurnTo);
    const Eigen::Isometry3d h = odekit::body_pose(handle_);
    const Eigen::AngleAxisd down(next - phi, h.linear().col(1));
    odekit::act_toward(*arm_, h.translation() + down * (g - h.translation()), grip_orientation(theta, next), 1.0, act);
  } else if (off.norm() < kReachTol && turn < kTurnTol) {
    odekit::act_toward(*arm_, g, grip, 1.0, act);
  } else if (std::hypot(off.x(), off.y()) < kAlignTol && turn < kTurnTol) {
    odekit::act_toward(*arm_, g, grip, kOpenCommand, act);
  } else {
    odekit::act_toward(*arm_, g + Eigen::Vector3d(0, 0, kHover), grip, kOpenCommand, act);
  }
}

void Door::bound_object_obs(sdk::EnvSpec& s) const {
  // The panel and the lever turn about the hinge (placed within 1 cm of kHinge): every point of
  // them stays within 0.5 m of it. The differences to the TCP span that box and tcp_box(). The
  // angles lie between their stops (0 and kHingeMax, kHandleMax), with 0.05 rad of margin.
  const odekit::Workspace parts{{kHinge[0] - 0.5, kHinge[1] - 0.5, kHinge[2] - 0.5},
                                {kHinge[0] + 0.5, kHinge[1] + 0.5, kHinge[2] + 0.5}};
  odekit::bound_point(s, 0, parts);
  odekit::bound_point(s, 3, parts);
  odekit::bound_difference(s, 6, parts, tcp_box());
  odekit::bound_difference(s, 9, parts, tcp_box());
  s.bound_obs(12, 1, -0.05f, float(kHingeMax) + 0.05f);
  s.bound_obs(13, 1, -0.05f, float(kHandleMax) + 0.05f);
}

void Door::observe(std::span<float> obs) const {
  // Object state (14): door position, handle position, door - TCP, handle - TCP, hinge angle,
  // handle angle; then proprio (32).
  const odekit::Vec3 door = odekit::position(door_);
  const dReal* lever = dGeomGetPosition(lever_);
  const Eigen::Vector3d tcp = arm_->tcp().translation();
  for (int i = 0; i < 3; ++i) {
    obs[i] = static_cast<float>(door[i]);
    obs[3 + i] = static_cast<float>(lever[i]);
    obs[6 + i] = static_cast<float>(door[i] - tcp[i]);
    obs[9 + i] = static_cast<float>(lever[i] - tcp[i]);
  }
  obs[12] = static_cast<float>(hinge_angle());
  obs[13] = static_cast<float>(handle_angle());
  arm_->write_proprio(obs.subspan(14, odekit::Arm::kProprioDim));
}

namespace {
constexpr uint32_t kStateMagic = 0x444f4f31;  // "DOO1"
}  // namespace

std::vector<uint8_t> Door::save_state() const {
  odekit::StateWriter out;
  save_header(out, kStateMagic);
  if (world_) {
    out.put(yaw_);
    const std::array<double, 3> h{hinge_point_.x(), hinge_point_.y(), hinge_point_.z()};
    out.put(h);
    out.put(odekit::body_state(door_));
    out.put(odekit::body_state(handle_));
    arm_->save(out);
  }
  return out.take();
}

void Door::load_state(std::span<const uint8_t> bytes) {
  odekit::StateReader in(bytes, "door");
  if (!load_header(in, kStateMagic)) return;
  const auto yaw = in.get<double>();
  const auto h = in.get<std::array<double, 3>>();
  const auto door = in.get<odekit::BodyState>();
  const auto handle = in.get<odekit::BodyState>();
  odekit::panda::Joints q;
  for (int i = 0; i < odekit::panda::kDof; ++i) q[i] = odekit::panda::kStart[i];
  // Rebuilt closed at the saved placement (so the hinges read from the same zero), then moved.
  build_scene(q, {h[0] - kHinge[0], h[1] - kHinge[1], h[2] - kHinge[2]}, yaw);
  odekit::set_body_state(door_, door);
  odekit::set_body_state(handle_, handle);
  arm_->load(in);
  in.finish();
  finish_load();
}

}  // namespace siglab::envs
