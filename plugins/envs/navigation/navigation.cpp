#include "navigation.hpp"

#include <odekit/bodies.hpp>
#include <siglab/sdk/config.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

namespace siglab::envs {
namespace {

// True if the segment p0 -> p1 meets the open axis-aligned rectangle (lo, hi) (Liang-Barsky on
// open slabs: the parameters t in [0, 1] where lo < p(t) < hi in both axes form an interval;
// the segment meets the interior iff that interval is not empty). Touching a face or running
// along it does not count, as for the point test.
bool segment_meets_open_box(const double p0[2], const double p1[2], const double lo[2], const double hi[2]) {
  double enter = -std::numeric_limits<double>::infinity(), leave = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 2; ++a) {
    const double d = p1[a] - p0[a];
    if (d == 0.0) {
      if (p0[a] <= lo[a] || p0[a] >= hi[a]) return false;
      continue;
    }
    const double t_lo = (lo[a] - p0[a]) / d, t_hi = (hi[a] - p0[a]) / d;
    enter = std::max(enter, std::min(t_lo, t_hi));
    leave = std::min(leave, std::max(t_lo, t_hi));
  }
  // Open in (enter, leave), closed in [0, 1].
  return enter < leave && enter < 1.0 && leave > 0.0;
}

}  // namespace

Navigation::Navigation(const sdk::Context& ctx)
    : horizon_(sdk::ConfigReader(ctx.config(), name, config_schema).get<uint32_t>("horizon")),
      noise_std_(sdk::ConfigReader(ctx.config(), name, config_schema).get<double>("noise_std")) {
  // Walls [80,100] x [-5,40] and [80,100] x [45,155]; the slit is y in (40, 45). The boxes are
  // 2 units thick in z around the plane z = 0 the point moves in.
  const double x = 0.5 * (kWallX0 + kWallX1), w = kWallX1 - kWallX0;
  const double low0 = -kWallOverhang, high1 = kHeight + kWallOverhang;
  walls_[0] = odekit::add_static_box(world_, {w, kSlitY0 - low0, 2}, {x, 0.5 * (low0 + kSlitY0), 0}, 1.0);
  walls_[1] = odekit::add_static_box(world_, {w, high1 - kSlitY1, 2}, {x, 0.5 * (kSlitY1 + high1), 0}, 1.0);
}

sdk::EnvSpec Navigation::spec() const {
  sdk::EnvSpec s;
  s.obs_dim = 2;
  s.act_dim = 2;
  s.horizon = horizon_;
  s.act_low = {-1.0f, -1.0f};
  s.act_high = {1.0f, 1.0f};
  s.reward_levels = {kCollisionReward, -1.0f, 0.0f};
  s.level_terminal = {1, 0, 1};
  s.level_success = {0, 0, 1};
  s.has_demonstrator = true;
  s.demo_episodes = 20;  // the MCAC paper's count for this task (Wilcox et al. 2022)
  s.control_dt = 0.0;  // not a physical time step
  s.bound_obs(0, 2, 0.0f, 1.0f);  // the box, as (x/180, y/150): the state is clamped into it
  return s;
}

bool Navigation::in_wall(double x, double y) const {
  // dGeomBoxPointDepth is > 0 strictly inside, 0 on the surface, < 0 outside.
  return dGeomBoxPointDepth(walls_[0], x, y, 0) > 0 || dGeomBoxPointDepth(walls_[1], x, y, 0) > 0;
}

bool Navigation::crosses_wall(double x0, double y0, double x1, double y1) const {
  const double p0[2] = {x0, y0}, p1[2] = {x1, y1};
  for (dGeomID wall : walls_) {
    // The walls' extents from their geoms, so the segment test and the scene cannot disagree.
    dVector3 size;
    dGeomBoxGetLengths(wall, size);
    const dReal* c = dGeomGetPosition(wall);
    const double lo[2] = {c[0] - 0.5 * size[0], c[1] - 0.5 * size[1]};
    const double hi[2] = {c[0] + 0.5 * size[0], c[1] + 0.5 * size[1]};
    if (segment_meets_open_box(p0, p1, lo, hi)) return true;
  }
  return false;
}

void Navigation::reset(uint64_t seed, std::span<float> obs) {
  rng_.reseed(seed);
  world_.seed_rand(seed);
  x_ = kStartX + rng_.normal();
  y_ = kStartY + rng_.normal();
  steps_ = 0;
  started_ = true;
  done_ = false;
  observe(obs);
}

sdk::StepResult Navigation::step(std::span<const float> act, std::span<float> next_obs) {
  if (!started_) throw sdk::Error(SIGLAB_E_BAD_STATE, "navigation: step before reset");
  if (done_) throw sdk::Error(SIGLAB_E_BAD_STATE, "navigation: step after the episode ended");
  const double ax = std::clamp(static_cast<double>(act[0]), -1.0, 1.0);
  const double ay = std::clamp(static_cast<double>(act[1]), -1.0, 1.0);
  const double nx = rng_.normal(), ny = rng_.normal();
  const double x0 = x_, y0 = y_;
  x_ = std::clamp(x_ + kMaxStep * ax + noise_std_ * nx, 0.0, kWidth);
  y_ = std::clamp(y_ + kMaxStep * ay + noise_std_ * ny, 0.0, kHeight);
  ++steps_;
  sdk::StepResult r;
  if (crosses_wall(x0, y0, x_, y_)) {  // the whole step, its end point included
    r.reward = kCollisionReward;
    r.terminated = true;
  } else if (std::hypot(x_ - kGoalX, y_ - kGoalY) < kGoalRadius) {
    r.reward = 0.0f;
    r.terminated = true;
    r.success = true;
  } else {
    r.reward = -1.0f;
  }
  r.truncated = !r.terminated && steps_ >= horizon_;
  done_ = r.terminated || r.truncated;
  observe(next_obs);
  return r;
}

void Navigation::demo_act(std::span<float> act) {
  if (!started_) throw sdk::Error(SIGLAB_E_BAD_STATE, "navigation: demo_act before reset");
  // MCAC's spb_expert: line up with the slit from its left, pass it, then head for the goal.
  double wx = kGoalX, wy = kGoalY;
  if (x_ < 101.0) {
    wx = (y_ > 40.0 && y_ < 45.0) ? 105.0 : 78.0;
    wy = 42.5;
  }
  double ax = (wx - x_) / 2.0, ay = (wy - y_) / 2.0;
  const double m = std::max(std::abs(ax), std::abs(ay));
  if (m > 0) {
    ax /= m;
    ay /= m;
  }
  act[0] = static_cast<float>(ax);
  act[1] = static_cast<float>(ay);
}

void Navigation::set_position(double x, double y) {
  x_ = x;
  y_ = y;
}

void Navigation::observe(std::span<float> obs) const {
  obs[0] = static_cast<float>(x_ / kWidth);
  obs[1] = static_cast<float>(y_ / kHeight);
}

static_assert(std::is_trivially_copyable_v<sdk::Rng>, "the RNG is saved as raw bytes");
constexpr uint32_t kStateMagic = 0x4e415631;  // "NAV1"

std::vector<uint8_t> Navigation::save_state() const {
  State s;
  std::memset(static_cast<void*>(&s), 0, sizeof s);  // no stray padding bytes in checkpoints
  s.magic = kStateMagic;
  s.x = x_;
  s.y = y_;
  s.steps = steps_;
  s.started = started_;
  s.done = done_;
  s.rng = rng_;
  std::vector<uint8_t> bytes(sizeof s);
  std::memcpy(bytes.data(), static_cast<const void*>(&s), sizeof s);
  return bytes;
}

void Navigation::load_state(std::span<const uint8_t> bytes) {
  if (bytes.size() != sizeof(State)) throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "navigation state: wrong size");
  State s;
  std::memcpy(static_cast<void*>(&s), bytes.data(), sizeof s);
  if (s.magic != kStateMagic) throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "navigation state: not a navigation checkpoint");
  if (!std::isfinite(s.x) || !std::isfinite(s.y))
    throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "navigation state: non-finite position");
  x_ = std::clamp(s.x, 0.0, kWidth);
  y_ = std::clamp(s.y, 0.0, kHeight);
  steps_ = s.steps;
  started_ = s.started != 0;
  done_ = s.done != 0;
  rng_ = s.rng;
}

void Navigation::scene(std::vector<siglab_scene_shape>& out) const {
  odekit::collect_scene(world_, out);
  out.push_back(odekit::sphere_shape(SIGLAB_SCENE_ROLE_GOAL, kGoalRadius, {kGoalX, kGoalY, 0}));
  if (started_) out.push_back(odekit::sphere_shape(SIGLAB_SCENE_ROLE_ROBOT, 1.0, {x_, y_, 0}));
}

}  // namespace siglab::envs
