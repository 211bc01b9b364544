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

Lift::Lift(const sdk::Context& ctx) : host_(ctx.host()), config_(odekit::read_arm_task_config(ctx.config())) {}

Lift::~Lift() {
  arm_.reset();
  world_.reset();
}

const odekit::Workspace& Lift::workspace() { return kWorkspace; }

sdk::EnvSpec Lift::spec() const {
  sdk::EnvSpec s;
  s.obs_dim = 42;
  s.act_dim = 7;
  s.horizon = config_.horizon;
  s.act_low.assign(7, -1.0f);
  s.act_high.assign(7, 1.0f);
  s.reward_levels = {-1.0f, 0.0f};
  s.level_terminal = {0, 1};
  s.level_success = {0, 1};
  s.has_demonstrator = true;
  s.control_dt = config_.substeps * config_.dt;
  return s;
}

void Lift::build_scene(const odekit::panda::Joints& q, const odekit::Vec3& cube_pos, double yaw) {
  arm_.reset();
  world_ = std::make_unique<odekit::World>(world_params_, &host_);
  // The table top is a plane (box-plane contacts are cheap), drawn as the table's slab.
  odekit::add_floor(*world_, kTableTop, kCubeMu);
  world_->add_visual(odekit::box_shape(SIGLAB_SCENE_ROLE_FIXTURE, {kTableSize, kTableSize, 0.05},
                                       {0, 0, kTableTop - 0.025}));
  const odekit::Vec3 size{2 * half_[0], 2 * half_[1], 2 * half_[2]};
  const Eigen::Quaterniond r(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  cube_ = odekit::add_box(*world_, size, kDensity * size[0] * size[1] * size[2], cube_pos, kCubeMu,
                          {r.w(), r.x(), r.y(), r.z()});
  odekit::World::set_role(cube_.geom, SIGLAB_SCENE_ROLE_TARGET);
  odekit::ArmParams p;
  p.base = odekit::mount_base({0, 0, kTableTop + kStartHeight});
  p.finger_force = config_.finger_force;
  arm_ = std::make_unique<odekit::Arm>(*world_, p, q, odekit::panda::kFingerTravel);
}

void Lift::reset(uint64_t seed, std::span<float> obs) {
  rng_.reseed(seed);
  const odekit::panda::Joints q = odekit::sample_start_posture(rng_);
  for (double& h : half_) h = rng_.uniform(kHalfLo, kHalfHi);
  const double x = rng_.uniform(-kPlace, kPlace), y = rng_.uniform(-kPlace, kPlace);
  const double yaw = rng_.uniform(-EIGEN_PI, EIGEN_PI);
  build_scene(q, {x, y, kTableTop + half_[2]}, yaw);
  world_->seed_rand(seed);
  steps_ = 0;
  done_ = false;
  observe(obs);
}

void Lift::require_running(const char* what) const {
  if (!world_) throw sdk::Error(SIGLAB_E_BAD_STATE, std::string("lift: ") + what + " before reset");
  if (done_) throw sdk::Error(SIGLAB_E_BAD_STATE, std::string("lift: ") + what + " after the episode ended");
}

sdk::StepResult Lift::step(std::span<const float> act, std::span<float> next_obs) {
  require_running("step");
  float a[7];
  for (int i = 0; i < 7; ++i) a[i] = std::clamp(act[i], -1.0f, 1.0f);
  odekit::apply_arm_action(*arm_, a, kWorkspace);
  odekit::run_arm_step(*world_, *arm_, config_.substeps, config_.dt);
  ++steps_;
  if (!arm_->finite() || !odekit::finite_state(cube_.body)) {
    done_ = true;
    throw sdk::Error(SIGLAB_E_NUMERIC, "lift: the simulation diverged (non-finite state); reset the episode");
  }
  observe(next_obs);
  sdk::StepResult r;
  r.success = odekit::position(cube_.body)[2] > kTableTop + kLiftSuccess;
  r.reward = r.success ? 0.0f : -1.0f;
  r.terminated = r.success;
  r.truncated = !r.terminated && steps_ >= config_.horizon;
  done_ = r.terminated || r.truncated;
  return r;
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
  out.put(kStateMagic);
  out.put(static_cast<uint8_t>(world_ ? 1 : 0));
  if (world_) {
    out.put(steps_);
    out.put(static_cast<uint8_t>(done_));
    out.put(rng_);
    out.put(half_);
    out.put(world_->rand_state());
    out.put(odekit::body_state(cube_.body));
    arm_->save(out);
  }
  return out.take();
}

void Lift::load_state(std::span<const uint8_t> bytes) {
  odekit::StateReader in(bytes, "lift");
  if (in.get<uint32_t>() != kStateMagic) throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "lift state: not a lift checkpoint");
  if (in.get<uint8_t>() == 0) {
    in.finish();
    arm_.reset();
    world_.reset();
    return;
  }
  const auto steps = in.get<uint32_t>();
  const bool done = in.get<uint8_t>() != 0;
  const auto rng = in.get<sdk::Rng>();
  half_ = in.get<odekit::Vec3>();
  const auto rand_state = in.get<unsigned long>();
  const auto cube = in.get<odekit::BodyState>();
  odekit::panda::Joints q;
  for (int i = 0; i < odekit::panda::kDof; ++i) q[i] = odekit::panda::kStart[i];
  build_scene(q, cube.pos, 0.0);
  odekit::set_body_state(cube_.body, cube);
  arm_->load(in);
  in.finish();
  world_->set_rand_state(rand_state);
  steps_ = steps;
  done_ = done;
  rng_ = rng;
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

void Lift::scene(std::vector<siglab_scene_shape>& out) const {
  if (world_) odekit::collect_scene(*world_, out);
}

}  // namespace siglab::envs
