#include "push.hpp"

#include <odekit/config.hpp>
#include <odekit/state.hpp>

#include <algorithm>
#include <cmath>

namespace siglab::envs {
namespace {

constexpr double kLimit = 0.4;  // palm target within +-0.4 of its start in x and y
constexpr double kNoise = 0.004, kAlignTol = 1e-3, kPushUntil = 0.1, kRetractTipY = 0.04;
// Settling: the blocks start 3 cm into each other (as in the original); the overlap is resolved
// with a low correcting speed so they part gently, then they rest. Their footprints are inflated
// by kSettleInflate while settling, so they come to rest about 2 mm apart rather than in resting
// contact: each block then stays its own ODE island until pushed (dWorldStep ran 5x faster).
constexpr double kSettleTime = 1.5, kSettleDt = 0.005, kSettleCorrectingVel = 0.05, kSettleInflate = 0.003;

}  // namespace

Push::Push(const sdk::Context& ctx)
    : host_(ctx.host()),
      horizon_(static_cast<uint32_t>(odekit::config_int(ctx.config(), "horizon", 150, 1, 100000))),
      substeps_(static_cast<int>(odekit::config_int(ctx.config(), "substeps", 20, 1, 1000))),
      dt_(odekit::config_number(ctx.config(), "physics_dt", 0.005, 0.0005, 0.01)) {
  const int iterations = static_cast<int>(odekit::config_int(ctx.config(), "quickstep_iterations", 0, 0, 1000));
  if (iterations > 0) {
    world_params_.solver = odekit::Solver::kQuickStep;
    world_params_.quickstep_iterations = iterations;
  }
}

Push::~Push() {
  gripper_.reset();
  world_.reset();
}

sdk::EnvSpec Push::spec() const {
  sdk::EnvSpec s;
  s.obs_dim = 27;
  s.act_dim = 2;
  s.horizon = horizon_;
  s.act_low.assign(2, -1.0f);
  s.act_high.assign(2, 1.0f);
  s.reward_levels = {-3.0f, -2.0f, -1.0f, 0.0f};
  s.level_terminal = {0, 0, 0, 1};
  s.level_success = {0, 0, 0, 1};
  s.has_demonstrator = true;
  s.demo_episodes = 500;  // MCAC's count for this task (algorithms.md)
  s.control_dt = substeps_ * dt_;
  odekit::bound_tabletop_obs(s, 3);
  return s;
}

void Push::build_scene(const odekit::WorldParams& params, double inflate) {
  gripper_.reset();
  world_ = std::make_unique<odekit::World>(params, &host_);
  odekit::add_table_with_walls(*world_, 0.6, 0.45, 0.1, 0.0);
  for (int i = 0; i < 3; ++i)
    blocks_[i] = odekit::add_box(*world_, {kBlockSize[0] + inflate, kBlockSize[1] + inflate, kBlockSize[2]}, kBlockMass,
                                 {kBlockX[i], kBlockY, 0.5 * kBlockSize[2]}, kBlockMu);
  odekit::GripperParams g;
  g.start = kPalmStart;
  g.finger_size = {0.02, kFingerLength, 0.04};
  g.finger_offset_y = kFingerOffsetY;
  g.open_gap = 0.02;
  g.travel = 0.0;
  g.movable_fingers = false;
  g.mu = 0.0;
  gripper_ = std::make_unique<odekit::Gripper>(*world_, g);
}

void Push::reset(uint64_t seed, std::span<float> obs) {
  rng_.reseed(seed);
  // The reset is deterministic, so the settling phase runs once per instance and its result is
  // cached. dWorldStep keeps no state between steps but the bodies', so a fresh world given the
  // settled body states continues exactly as the settling world would have.
  if (!settled_) {
    odekit::WorldParams settle;  // always dWorldStep: the cache must not depend on a seed
    settle.max_correcting_vel = kSettleCorrectingVel;
    build_scene(settle, kSettleInflate);
    for (int k = 0; k < static_cast<int>(kSettleTime / kSettleDt); ++k) {
      gripper_->drive(kPalmStart, kSettleDt);
      world_->step(kSettleDt);
    }
    std::array<odekit::BodyState, 3> s;
    for (int i = 0; i < 3; ++i) s[i] = odekit::body_state(blocks_[i].body);
    settled_ = s;
  }
  build_scene(world_params_, 0.0);
  world_->seed_rand(seed);
  for (int i = 0; i < 3; ++i) odekit::set_body_state(blocks_[i].body, (*settled_)[i]);
  target_ = kPalmStart;
  steps_ = 0;
  expert_block_ = 0;
  done_ = false;
  observe(obs);
}

void Push::require_running(const char* what) const {
  if (!world_) throw sdk::Error(SIGLAB_E_BAD_STATE, std::string("push: ") + what + " before reset");
  if (done_) throw sdk::Error(SIGLAB_E_BAD_STATE, std::string("push: ") + what + " after the episode ended");
}

bool Push::block_done(const odekit::Vec3& p) { return std::abs(p[1]) > 0.075 && std::abs(p[0]) < 0.2; }

int Push::blocks_done() const {
  int n = 0;
  for (const auto& b : blocks_) n += block_done(odekit::position(b.body)) ? 1 : 0;
  return n;
}

double Push::tip_y() const { return gripper_->palm()[1] + kFingerOffsetY - 0.5 * kFingerLength; }

sdk::StepResult Push::step(std::span<const float> act, std::span<float> next_obs) {
  require_running("step");
  const double ax = std::clamp(static_cast<double>(act[0]), -1.0, 1.0);
  const double ay = std::clamp(static_cast<double>(act[1]), -1.0, 1.0);
  const odekit::Vec3 lo{kPalmStart[0] - kLimit, kPalmStart[1] - kLimit, kPalmStart[2]};
  const odekit::Vec3 hi{kPalmStart[0] + kLimit, kPalmStart[1] + kLimit, kPalmStart[2]};
  const odekit::Vec3 next =
      odekit::clip({target_[0] + kMoveScale * ax, target_[1] + kMoveScale * ay, target_[2]}, lo, hi);
  odekit::run_control_step(*world_, *gripper_, target_, next, substeps_, dt_);
  target_ = next;
  ++steps_;
  bool finite = gripper_->finite();
  for (const auto& b : blocks_) finite = finite && odekit::finite_state(b.body);
  if (!finite) {
    done_ = true;
    throw sdk::Error(SIGLAB_E_NUMERIC, "push: the simulation diverged (non-finite state); reset the episode");
  }
  observe(next_obs);
  const int n = blocks_done();
  sdk::StepResult r;
  r.success = n == 3;
  r.reward = static_cast<float>(n - 3);
  r.terminated = r.success;
  r.truncated = !r.terminated && steps_ >= horizon_;
  done_ = r.terminated || r.truncated;
  return r;
}

void Push::demo_act(std::span<float> act) {
  require_running("demo_act");
  // MCAC's expert: for each block in order, line up in x, push toward -y until |y| >= 0.1,
  // retract, go on to the next block.
  double u[2] = {0, 0};
  if (expert_block_ < 3) {
    const odekit::Vec3 b = odekit::position(blocks_[expert_block_].body);
    const double dx = b[0] - gripper_->palm()[0];
    if (std::abs(dx) > kAlignTol) u[0] = dx;
    else if (std::abs(b[1]) < kPushUntil) u[1] = -kMoveScale;
    else if (tip_y() < kRetractTipY) u[1] = kMoveScale;
    else ++expert_block_;
  }
  for (int i = 0; i < 2; ++i)
    act[i] = static_cast<float>(std::clamp((u[i] + rng_.normal(0.0, kNoise)) / kMoveScale, -1.0, 1.0));
}

namespace {
constexpr uint32_t kStateMagic = 0x50534831;  // "PSH1"
}  // namespace

std::vector<uint8_t> Push::save_state() const {
  odekit::StateWriter out;
  out.put(kStateMagic);
  out.put(static_cast<uint8_t>(world_ ? 1 : 0));
  if (world_) {
    out.put(steps_);
    out.put(static_cast<uint8_t>(done_));
    out.put(expert_block_);
    out.put(target_);
    out.put(rng_);
    out.put(world_->rand_state());
    for (const auto& b : blocks_) out.put(odekit::body_state(b.body));
    gripper_->save(out);
  }
  return out.take();
}

void Push::load_state(std::span<const uint8_t> bytes) {
  odekit::StateReader in(bytes, "push");
  if (in.get<uint32_t>() != kStateMagic) throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "push state: not a push checkpoint");
  if (in.get<uint8_t>() == 0) {
    in.finish();
    gripper_.reset();
    world_.reset();
    return;
  }
  const auto steps = in.get<uint32_t>();
  const bool done = in.get<uint8_t>() != 0;
  const auto expert_block = in.get<int>();
  const auto target = in.get<odekit::Vec3>();
  const auto rng = in.get<sdk::Rng>();
  const auto rand_state = in.get<unsigned long>();
  std::array<odekit::BodyState, 3> blocks;
  for (auto& b : blocks) b = in.get<odekit::BodyState>();
  build_scene(world_params_, 0.0);
  for (int i = 0; i < 3; ++i) odekit::set_body_state(blocks_[i].body, blocks[i]);
  gripper_->load(in);
  in.finish();
  world_->set_rand_state(rand_state);
  steps_ = steps;
  done_ = done;
  expert_block_ = std::clamp(expert_block, 0, 3);
  target_ = target;
  rng_ = rng;
}

void Push::observe(std::span<float> obs) const { odekit::write_tabletop_obs(*gripper_, blocks_, obs); }

void Push::scene(std::vector<siglab_scene_shape>& out) const {
  if (world_) odekit::collect_scene(*world_, out);
}

}  // namespace siglab::envs
