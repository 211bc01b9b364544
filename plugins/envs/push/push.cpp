#include "push.hpp"

#include <siglab/sdk/config.hpp>

#include <algorithm>
#include <cmath>

namespace siglab::envs {
namespace {

const std::string kSchema =
    sdk::extend_schema(odekit::kTabletopConfigSchema, R"json({"properties": {"horizon": {"default": 150}}})json");

constexpr double kLimit = 0.4;  // palm target within +-0.4 of its start in x and y
constexpr double kNoise = 0.004, kAlignTol = 1e-3, kPushUntil = 0.1, kRetractTipY = 0.04;
// Settling: the blocks start 3 cm into each other (as in the original); the overlap is resolved
// with a low correcting speed so they part gently, then they rest. Their footprints are inflated
// by kSettleInflate while settling, so they come to rest about 2 mm apart rather than in resting
// contact: each block then stays its own ODE island until pushed (dWorldStep ran 5x faster).
constexpr double kSettleTime = 1.5, kSettleDt = 0.005, kSettleCorrectingVel = 0.05, kSettleInflate = 0.003;

constexpr uint32_t kStateMagic = 0x50534832;  // "PSH2": the expert's block after the gripper

const odekit::TabletopTask kTask{.name = Push::name, .magic = kStateMagic, .act_dim = 2, .move_axes = 2,
                                     .move_scale = Push::kMoveScale, .palm_start = Push::kPalmStart,
                                     .low = {-kLimit, -kLimit, 0.0}, .high = {kLimit, kLimit, 0.0},
                                     .config_schema = kSchema.c_str()};

}  // namespace

const char* const Push::config_schema = kSchema.c_str();

Push::Push(const sdk::Context& ctx) : TabletopEnv(ctx, kTask) {}

void Push::task_spec(sdk::EnvSpec& s) const {
  s.reward_levels = {-3.0f, -2.0f, -1.0f, 0.0f};
  s.level_terminal = {0, 0, 0, 1};
  s.level_success = {0, 0, 0, 1};
  s.demo_episodes = 500;  // the MCAC paper's count for this task (Wilcox et al. 2022)
}

void Push::build_scene(const odekit::WorldParams& params, double inflate) {
  make_world(params);
  odekit::add_table_with_walls(*world_, 0.6, 0.45, 0.1, 0.0);
  for (int i = 0; i < 3; ++i)
    blocks_[i] = odekit::add_box(*world_, {kBlockSize[0] + inflate, kBlockSize[1] + inflate, kBlockSize[2]}, kBlockMass,
                                 {kBlockX[i], kBlockY, 0.5 * kBlockSize[2]}, kBlockMu);
  odekit::GripperParams g = gripper_params();
  g.finger_size = {0.02, kFingerLength, 0.04};
  g.finger_offset_y = kFingerOffsetY;
  g.open_gap = 0.02;
  g.travel = 0.0;
  g.movable_fingers = false;
  g.mu = 0.0;
  g.palm_force = kPusherForce;
  gripper_ = std::make_unique<odekit::Gripper>(*world_, g);
}

void Push::build_episode() {
  // The reset is deterministic, so the settling phase runs once per instance and its result is
  // cached. dWorldStep keeps no state between steps but the bodies', so a fresh world given the
  // settled body states continues exactly as the settling world would have.
  if (!settled_) {
    odekit::WorldParams settle;  // always dWorldStep: the cache must not depend on a seed
    settle.max_correcting_vel = kSettleCorrectingVel;
    settle.redo_failed_lcp = true;
    build_scene(settle, kSettleInflate);
    for (int k = 0; k < static_cast<int>(kSettleTime / kSettleDt); ++k) {
      gripper_->drive(kPalmStart, kSettleDt);
      world_->step(kSettleDt);
    }
    std::array<odekit::BodyState, 3> s;
    for (int i = 0; i < 3; ++i) s[i] = odekit::body_state(blocks_[i].body);
    settled_ = s;
  }
  build_scene(world_params(), 0.0);
  for (int i = 0; i < 3; ++i) odekit::set_body_state(blocks_[i].body, (*settled_)[i]);
  expert_block_ = 0;
}

bool Push::block_done(const odekit::Vec3& p) { return std::abs(p[1]) > 0.075 && std::abs(p[0]) < 0.2; }

int Push::blocks_done() const {
  int n = 0;
  for (const auto& b : blocks_) n += block_done(odekit::position(b.body)) ? 1 : 0;
  return n;
}

double Push::tip_y() const { return gripper_->palm()[1] + kFingerOffsetY - 0.5 * kFingerLength; }

sdk::StepResult Push::score() const {
  const int n = blocks_done();
  sdk::StepResult r;
  r.success = n == 3;
  r.reward = static_cast<float>(n - 3);
  r.terminated = r.success;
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
    act[i] = static_cast<float>(std::clamp((u[i] + rng().normal(0.0, kNoise)) / kMoveScale, -1.0, 1.0));
}

void Push::load_rest(odekit::StateReader& in) { expert_block_ = std::clamp(in.get<int>(), 0, 3); }

}  // namespace siglab::envs
