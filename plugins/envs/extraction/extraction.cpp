#include "extraction.hpp"

#include <odekit/config.hpp>
#include <odekit/state.hpp>

#include <algorithm>
#include <cmath>

namespace siglab::envs {
namespace {

// Palm target limits relative to its start (spec: x, y in [-0.4, 0.4], z in [-0.05, 0.15]).
constexpr odekit::Vec3 kLow{-0.4, -0.4, -0.05}, kHigh{0.4, 0.4, 0.15};
// Expert commands [m]: raw, before the N(0, 0.004^2) noise and the division by the action scale.
constexpr double kNoise = 0.004, kFingerOpen = -0.02, kFingerClose = 0.06, kLiftSpeed = 0.05;
constexpr double kAlignTol = 0.02, kApproachTol = 0.04, kGripWidth = Extraction::kBlockSize[0] + 0.003;
// The approach is measured from a point this far behind the jaw centre (the original measured
// from the gripper origin plus a "jaw length"): with 2 cm moves and the 4 cm tolerance the
// fingers then stop centred on the block, within +-1 cm.
constexpr double kApproachRef = 0.03;

}  // namespace

Extraction::Extraction(const sdk::Context& ctx)
    : host_(ctx.host()),
      horizon_(static_cast<uint32_t>(odekit::config_int(ctx.config(), "horizon", 50, 1, 100000))),
      substeps_(static_cast<int>(odekit::config_int(ctx.config(), "substeps", 20, 1, 1000))),
      dt_(odekit::config_number(ctx.config(), "physics_dt", 0.005, 0.0005, 0.01)),
      finger_force_(odekit::config_number(ctx.config(), "finger_force", 20.0, 1.0, 200.0)) {
  const int iterations = static_cast<int>(odekit::config_int(ctx.config(), "quickstep_iterations", 0, 0, 1000));
  if (iterations > 0) {
    world_params_.solver = odekit::Solver::kQuickStep;
    world_params_.quickstep_iterations = iterations;
  }
}

Extraction::~Extraction() {
  gripper_.reset();
  world_.reset();
}

sdk::EnvSpec Extraction::spec() const {
  sdk::EnvSpec s;
  s.obs_dim = 27;
  s.act_dim = 4;
  s.horizon = horizon_;
  s.act_low.assign(4, -1.0f);
  s.act_high.assign(4, 1.0f);
  s.reward_levels = {-1.0f, 0.0f};
  s.level_terminal = {0, 1};
  s.level_success = {0, 1};
  s.has_demonstrator = true;
  s.demo_episodes = 50;  // MCAC's count for this task (algorithms.md)
  s.control_dt = substeps_ * dt_;
  odekit::bound_tabletop_obs(s, 3);
  return s;
}

void Extraction::build_scene(double red_x, double row_y) {
  gripper_.reset();
  world_ = std::make_unique<odekit::World>(world_params_, &host_);
  odekit::add_table_with_walls(*world_, 0.6, 0.45, 0.1, 0.1);
  for (int i = 0; i < 3; ++i)
    blocks_[i] = odekit::add_box(*world_, kBlockSize, kBlockMass, {red_x + (i - 1) * kSpacing, row_y, kRestZ}, kBlockMu);
  odekit::World::set_role(blocks_[1].geom, SIGLAB_SCENE_ROLE_TARGET);
  odekit::GripperParams g;
  g.start = kPalmStart;
  g.finger_size = {0.003, 0.08, 0.04};
  g.finger_offset_y = kJawOffsetY;
  g.open_gap = kOpenGap;
  g.travel = kTravel;
  g.finger_force = finger_force_;
  g.mu = 1.0;
  gripper_ = std::make_unique<odekit::Gripper>(*world_, g);
}

void Extraction::reset(uint64_t seed, std::span<float> obs) {
  rng_.reseed(seed);
  // The row stands across y at a uniform offset; the red block's x is N(0, 0.05^2) and its
  // neighbours stand kSpacing either side of it (2 cm gaps: the fingers fit between).
  const double row_y = rng_.uniform(-0.2, -0.05);
  const double red_x = rng_.normal(0.0, 0.05);
  build_scene(red_x, row_y);
  world_->seed_rand(seed);
  gripper_->set_finger_target(0.0);
  target_ = kPalmStart;
  steps_ = 0;
  done_ = false;
  observe(obs);
}

void Extraction::require_running(const char* what) const {
  if (!world_) throw sdk::Error(SIGLAB_E_BAD_STATE, std::string("extraction: ") + what + " before reset");
  if (done_) throw sdk::Error(SIGLAB_E_BAD_STATE, std::string("extraction: ") + what + " after the episode ended");
}

sdk::StepResult Extraction::step(std::span<const float> act, std::span<float> next_obs) {
  require_running("step");
  double a[4];
  for (int i = 0; i < 4; ++i) a[i] = std::clamp(static_cast<double>(act[i]), -1.0, 1.0);
  const odekit::Vec3 lo{kPalmStart[0] + kLow[0], kPalmStart[1] + kLow[1], kPalmStart[2] + kLow[2]};
  const odekit::Vec3 hi{kPalmStart[0] + kHigh[0], kPalmStart[1] + kHigh[1], kPalmStart[2] + kHigh[2]};
  const odekit::Vec3 next = odekit::clip(
      {target_[0] + kMoveScale * a[0], target_[1] + kMoveScale * a[1], target_[2] + kMoveScale * a[2]}, lo, hi);
  gripper_->set_finger_target(kFingerScale * a[3]);
  odekit::run_control_step(*world_, *gripper_, target_, next, substeps_, dt_);
  target_ = next;
  ++steps_;
  bool finite = gripper_->finite();
  for (const auto& b : blocks_) finite = finite && odekit::finite_state(b.body);
  if (!finite) {
    done_ = true;
    throw sdk::Error(SIGLAB_E_NUMERIC, "extraction: the simulation diverged (non-finite state); reset the episode");
  }
  observe(next_obs);
  sdk::StepResult r;
  r.success = odekit::position(blocks_[1].body)[2] - kRestZ >= kLiftSuccess;
  r.reward = r.success ? 0.0f : -1.0f;
  r.terminated = r.success;
  r.truncated = !r.terminated && steps_ >= horizon_;
  done_ = r.terminated || r.truncated;
  return r;
}

void Extraction::demo_act(std::span<float> act) {
  require_running("demo_act");
  // MCAC's expert, in the world frame: line up with the red block along the row (x), approach
  // along y with the fingers open (still correcting x: the fingers pass through 2 cm gaps), close
  // until the jaw is on the block, then lift.
  const odekit::Vec3 jaw = gripper_->jaw_centre();
  const odekit::Vec3 red = odekit::position(blocks_[1].body);
  const double dx = red[0] - jaw[0], dy = red[1] - (jaw[1] + kApproachRef);
  double u[4] = {0, 0, 0, kFingerOpen};
  if (std::abs(dx) > kAlignTol) {
    u[0] = dx;
  } else if (std::abs(dy) > kApproachTol) {
    u[0] = dx;
    u[1] = dy;
  } else if (gripper_->jaw_width() > kGripWidth) {
    u[3] = kFingerClose;
  } else {
    u[2] = kLiftSpeed;
    u[3] = kFingerClose;
  }
  const double scale[4] = {kMoveScale, kMoveScale, kMoveScale, kFingerScale};
  for (int i = 0; i < 4; ++i)
    act[i] = static_cast<float>(std::clamp((u[i] + rng_.normal(0.0, kNoise)) / scale[i], -1.0, 1.0));
}

namespace {
constexpr uint32_t kStateMagic = 0x45585431;  // "EXT1"
}  // namespace

std::vector<uint8_t> Extraction::save_state() const {
  odekit::StateWriter out;
  out.put(kStateMagic);
  out.put(static_cast<uint8_t>(world_ ? 1 : 0));
  if (world_) {
    out.put(steps_);
    out.put(static_cast<uint8_t>(done_));
    out.put(target_);
    out.put(rng_);
    out.put(world_->rand_state());
    for (const auto& b : blocks_) out.put(odekit::body_state(b.body));
    gripper_->save(out);
  }
  return out.take();
}

void Extraction::load_state(std::span<const uint8_t> bytes) {
  odekit::StateReader in(bytes, "extraction");
  if (in.get<uint32_t>() != kStateMagic)
    throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "extraction state: not an extraction checkpoint");
  if (in.get<uint8_t>() == 0) {
    in.finish();
    gripper_.reset();
    world_.reset();
    return;
  }
  const auto steps = in.get<uint32_t>();
  const bool done = in.get<uint8_t>() != 0;
  const auto target = in.get<odekit::Vec3>();
  const auto rng = in.get<sdk::Rng>();
  const auto rand_state = in.get<unsigned long>();
  std::array<odekit::BodyState, 3> blocks;
  for (auto& b : blocks) b = in.get<odekit::BodyState>();
  build_scene(0.0, -0.1);
  for (int i = 0; i < 3; ++i) odekit::set_body_state(blocks_[i].body, blocks[i]);
  gripper_->load(in);
  in.finish();
  world_->set_rand_state(rand_state);
  steps_ = steps;
  done_ = done;
  target_ = target;
  rng_ = rng;
}

void Extraction::observe(std::span<float> obs) const { odekit::write_tabletop_obs(*gripper_, blocks_, obs); }

void Extraction::scene(std::vector<siglab_scene_shape>& out) const {
  if (world_) odekit::collect_scene(*world_, out);
}

}  // namespace siglab::envs
