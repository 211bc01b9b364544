#include "extraction.hpp"

#include <siglab/sdk/config.hpp>

#include <algorithm>
#include <cmath>

namespace siglab::envs {
namespace {

const std::string kSchema = sdk::extend_schema(odekit::kTabletopConfigSchema, R"json({"properties": {
  "finger_force": {"type": "number", "default": 20.0, "minimum": 1, "maximum": 200,
                   "description": "force limit of each finger's slider motor [N]"}}})json");

// Palm target limits relative to its start (docs/tasks.md: x, y in [-0.4, 0.4], z in [-0.05, 0.15]).
constexpr odekit::Vec3 kLow{-0.4, -0.4, -0.05}, kHigh{0.4, 0.4, 0.15};
// Expert commands [m]: raw, before the N(0, 0.004^2) noise and the division by the action scale.
constexpr double kNoise = 0.004, kFingerOpen = -0.02, kFingerClose = 0.06, kLiftSpeed = 0.05;
constexpr double kAlignTol = 0.02, kApproachTol = 0.04, kGripWidth = Extraction::kBlockSize[0] + 0.003;
// The approach is measured from a point this far behind the jaw centre (the original measured
// from the gripper origin plus a "jaw length"): with 2 cm moves and the 4 cm tolerance the
// fingers then stop centred on the block, within +-1 cm.
constexpr double kApproachRef = 0.03;
constexpr uint32_t kStateMagic = 0x45585431;  // "EXT1"

const odekit::TabletopTask kTask{.name = Extraction::name, .magic = kStateMagic, .act_dim = 4, .move_axes = 3,
                                     .move_scale = Extraction::kMoveScale, .palm_start = Extraction::kPalmStart,
                                     .low = kLow, .high = kHigh, .config_schema = kSchema.c_str()};

}  // namespace

const char* const Extraction::config_schema = kSchema.c_str();

Extraction::Extraction(const sdk::Context& ctx)
    : TabletopEnv(ctx, kTask),
      finger_force_(sdk::ConfigReader(ctx.config(), name, config_schema).get<double>("finger_force")) {}

void Extraction::task_spec(sdk::EnvSpec& s) const {
  s.reward_levels = {-1.0f, 0.0f};
  s.level_terminal = {0, 1};
  s.level_success = {0, 1};
  s.demo_episodes = 50;  // the MCAC paper's count for this task (Wilcox et al. 2022)
}

void Extraction::build_scene(double red_x, double row_y) {
  make_world(world_params());
  odekit::add_table_with_walls(*world_, 0.6, 0.45, 0.1, 0.1);
  for (int i = 0; i < 3; ++i)
    blocks_[i] = odekit::add_box(*world_, kBlockSize, kBlockMass, {red_x + (i - 1) * kSpacing, row_y, kRestZ}, kBlockMu);
  odekit::World::set_role(blocks_[1].geom, SIGLAB_SCENE_ROLE_TARGET);
  odekit::GripperParams g = gripper_params();
  g.finger_size = {0.003, 0.08, 0.04};
  g.finger_offset_y = kJawOffsetY;
  g.open_gap = kOpenGap;
  g.travel = kTravel;
  g.finger_force = finger_force_;
  g.mu = 1.0;
  g.palm_force = kPalmForce;
  gripper_ = std::make_unique<odekit::Gripper>(*world_, g);
}

void Extraction::build_episode() {
  // The row stands across y at a uniform offset; the red block's x is N(0, 0.05^2) and its
  // neighbours stand kSpacing either side of it (2 cm gaps: the fingers fit between).
  const double row_y = rng().uniform(-0.2, -0.05);
  const double red_x = rng().normal(0.0, 0.05);
  build_scene(red_x, row_y);
  gripper_->set_finger_target(0.0);
}

void Extraction::apply_rest(std::span<const double> a) { gripper_->set_finger_target(kFingerScale * a[3]); }

sdk::StepResult Extraction::score() const {
  sdk::StepResult r;
  r.success = odekit::position(blocks_[1].body)[2] - kRestZ >= kLiftSuccess;
  r.reward = r.success ? 0.0f : -1.0f;
  r.terminated = r.success;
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
    act[i] = static_cast<float>(std::clamp((u[i] + rng().normal(0.0, kNoise)) / scale[i], -1.0, 1.0));
}

}  // namespace siglab::envs
