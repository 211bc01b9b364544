#include "lift.hpp"

#include <odekit/state.hpp>

#include <algorithm>
#include <cmath>

namespace siglab::envs {
namespace {

// The TCP target stays above the table (the pads' lower ends reach the top) and over it.
const odekit::Workspace kWorkspace{{-0.3, -0.3, Lift::kTableTop + 0.012}, {0.3, 0.3, Lift::kTableTop + 0.4}};
// Demonstrator: hover this far above the cube, align within these tolerances, lift to this height.
constexpr double kHover = 0.06, kAlignTol = 0.006, kTurnTol = 0.08, kDescendTol = 0.004, kLiftTo = 0.12;
constexpr double kGraspSlack = 0.004;  // the jaw counts as closed on the cube within this of its width

// The hand pointing straight down, fingers closing along the world's y (the start posture's
// orientation without its 0.13 rad tilt), turned by yaw about the world's z.
Eigen::Quaterniond down_turned(double yaw) {
  Eigen::Matrix3d down;
  down << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * down);
}

}  // namespace

const odekit::Workspace& Lift::lift_workspace() { return kWorkspace; }

void Lift::build_scene(const odekit::panda::Joints& q, const odekit::Vec3& cube_pos, double yaw) {
  arm_.reset();
  make_world();
  // The table top is a plane (box-plane contacts are cheap), drawn as the table's slab.
  // The hand and the pads meet it too (a static geom accepts the arm only where the task says so).
  const dGeomID table = odekit::add_floor(*world_, kTableTop, kCubeMu);
  dGeomSetCollideBits(table, odekit::kObject | odekit::kGripper);
  world_->add_visual(odekit::box_shape(SIGLAB_SCENE_ROLE_FIXTURE, {kTableSize, kTableSize, 0.05},
                                       {0, 0, kTableTop - 0.025}));
  const odekit::Vec3 size{2 * half_[0], 2 * half_[1], 2 * half_[2]};
  const Eigen::Quaterniond r(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  cube_ = odekit::add_box(*world_, size, kDensity * size[0] * size[1] * size[2], cube_pos, kCubeMu,
                          {r.w(), r.x(), r.y(), r.z()});
  odekit::World::set_role(cube_.geom, SIGLAB_SCENE_ROLE_TARGET);
  arm_ = std::make_unique<odekit::Arm>(*world_, arm_params({0, 0, kTableTop + kStartHeight}), q,
                                       odekit::panda::kFingerTravel);
}

void Lift::build(const odekit::panda::Joints& q) {
  for (double& h : half_) h = rng().uniform(kHalfLo, kHalfHi);
  const double x = rng().uniform(-kPlace, kPlace), y = rng().uniform(-kPlace, kPlace);
  const double yaw = rng().uniform(-EIGEN_PI, EIGEN_PI);
  build_scene(q, {x, y, kTableTop + half_[2]}, yaw);
}

// Lifted and held: a random arm can flick the cube 4 cm up, and a toss is not a lift.
bool Lift::success() const {
  return odekit::position(cube_.body)[2] > kTableTop + kLiftSuccess && arm_->pads_touch(cube_.geom);
}

void Lift::demo_act(std::span<float> act) {
  require_running("demo_act");
  const odekit::Vec3 c = odekit::position(cube_.body);
  const Eigen::Vector3d cube(c[0], c[1], c[2]);
  const dReal* m = dBodyGetRotation(cube_.body);  // row-major 3x4
  const Eigen::Vector3d ex(m[0], m[4], m[8]), ey(m[1], m[5], m[9]);
  // The cube's faces repeat every quarter turn: turn the jaw by the cube's yaw folded into
  // [-pi/4, pi/4), the smallest turn that puts the fingers on two opposite faces.
  const double yaw = std::atan2(ex.y(), ex.x());
  const double fold = yaw - EIGEN_PI / 2 * std::floor((yaw + EIGEN_PI / 4) / (EIGEN_PI / 2));
  const Eigen::Quaterniond grasp = down_turned(fold);
  const Eigen::Isometry3d tcp = arm_->tcp();
  const Eigen::Vector3d jaw_axis = tcp.linear().col(1);
  const double width = 2 * (std::abs(jaw_axis.dot(ex)) * half_[0] + std::abs(jaw_axis.dot(ey)) * half_[1]);
  const Eigen::Vector3d off = cube - tcp.translation();
  const double horizontal = std::hypot(off.x(), off.y());
  const bool held = arm_->jaw_width() < width + kGraspSlack && off.norm() < 0.02;
  const double turn = Eigen::Quaterniond(tcp.linear()).angularDistance(grasp);
  if (held) {
    odekit::act_toward(*arm_, {cube.x(), cube.y(), kTableTop + kLiftTo}, grasp, 1.0, act);
  } else if (horizontal > kAlignTol || turn > kTurnTol) {
    // Over the cube first (never sweep through it at its height), jaw open.
    const double z = std::max(tcp.translation().z(), cube.z() + (horizontal > 0.02 ? kHover : 0.0));
    odekit::act_toward(*arm_, {cube.x(), cube.y(), std::min(z, cube.z() + kHover)}, grasp, -1.0, act);
  } else if (tcp.translation().z() > cube.z() + kDescendTol) {
    odekit::act_toward(*arm_, cube, grasp, -1.0, act);
  } else {
    odekit::act_toward(*arm_, cube, grasp, 1.0, act);
  }
}

namespace {
constexpr uint32_t kStateMagic = 0x4c494631;  // "LIF1"
}  // namespace

std::vector<uint8_t> Lift::save_state() const {
  odekit::StateWriter out;
  save_header(out, kStateMagic);
  if (world_) {
    out.put(half_);
    out.put(odekit::body_state(cube_.body));
    arm_->save(out);
  }
  return out.take();
}

void Lift::load_state(std::span<const uint8_t> bytes) {
  odekit::StateReader in(bytes, "lift");
  if (!load_header(in, kStateMagic)) return;
  half_ = in.get<odekit::Vec3>();
  const auto cube = in.get<odekit::BodyState>();
  odekit::panda::Joints q;
  for (int i = 0; i < odekit::panda::kDof; ++i) q[i] = odekit::panda::kStart[i];
  build_scene(q, cube.pos, 0.0);
  odekit::set_body_state(cube_.body, cube);
  arm_->load(in);
  in.finish();
  finish_load();
}

void Lift::bound_object_obs(sdk::EnvSpec& s) const {
  // The cube rests on the table top (a plane) or is held above it: within 0.5 m of the workspace
  // in x and y, and from just under the top to 0.6 m above it. TCP - cube: the two boxes' spread.
  const odekit::Workspace& w = kWorkspace;
  const odekit::Workspace cube{{w.lo[0] - 0.5, w.lo[1] - 0.5, kTableTop - 0.05}, {w.hi[0] + 0.5, w.hi[1] + 0.5, kTableTop + 0.6}};
  odekit::bound_point(s, 0, cube);
  s.bound_obs(3, 4, -1.0f, 1.0f);
  odekit::bound_difference(s, 7, tcp_box(), cube);
}

void Lift::observe(std::span<float> obs) const {
  // Object state (10): cube position, cube quaternion (x, y, z, w), TCP - cube; then proprio (32).
  const odekit::Vec3 c = odekit::position(cube_.body);
  const odekit::Quat q = odekit::orientation(cube_.body);  // (w, x, y, z)
  const Eigen::Vector3d tcp = arm_->tcp().translation();
  for (int i = 0; i < 3; ++i) {
    obs[i] = static_cast<float>(c[i]);
    obs[7 + i] = static_cast<float>(tcp[i] - c[i]);
  }
  for (int i = 0; i < 3; ++i) obs[3 + i] = static_cast<float>(q[1 + i]);
  obs[6] = static_cast<float>(q[0]);
  arm_->write_proprio(obs.subspan(10, odekit::Arm::kProprioDim));
}

}  // namespace siglab::envs
