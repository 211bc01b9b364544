#include "odekit/tabletop_env.hpp"

#include <siglab/sdk/config.hpp>

#include <algorithm>

namespace odekit {

TabletopEnv::TabletopEnv(const siglab::sdk::Context& ctx, const TabletopTask& task)
    : host_(ctx.host()), task_(task), name_(task.name) {
  // Values, ranges and the known keys: the task's schema (unknown keys are refused).
  const siglab::sdk::ConfigReader r(ctx.config(), task.name, task.config_schema);
  horizon_ = r.get<uint32_t>("horizon");
  substeps_ = r.get<int>("substeps");
  dt_ = r.get<double>("physics_dt");
  const int iterations = r.get<int>("quickstep_iterations");
  if (iterations > 0) {
    world_params_.solver = Solver::kQuickStep;
    world_params_.quickstep_iterations = iterations;
  }
  world_params_.redo_failed_lcp = true;  // every body here comes from World::create_body
}

TabletopEnv::~TabletopEnv() {
  gripper_.reset();
  world_.reset();
}

siglab::sdk::EnvSpec TabletopEnv::spec() const {
  siglab::sdk::EnvSpec s;
  s.obs_dim = 27;
  s.act_dim = task_.act_dim;
  s.horizon = horizon_;
  s.act_low.assign(task_.act_dim, -1.0f);
  s.act_high.assign(task_.act_dim, 1.0f);
  s.has_demonstrator = true;
  s.control_dt = substeps_ * dt_;
  bound_tabletop_obs(s, 3, task_.low, task_.high);  // the 27-value layout: the palm and three blocks
  task_spec(s);
  return s;
}

void TabletopEnv::make_world(const WorldParams& params) {
  gripper_.reset();
  world_ = std::make_unique<World>(params, &host_);
}

GripperParams TabletopEnv::gripper_params() const {
  GripperParams g;
  g.start = task_.palm_start;
  g.palm_max_speed = task_.move_scale / (substeps_ * dt_);
  return g;
}

void TabletopEnv::reset(uint64_t seed, std::span<float> obs) {
  rng_.reseed(seed);
  build_episode();
  world_->seed_rand(seed);
  target_ = task_.palm_start;
  steps_ = 0;
  done_ = false;
  write_tabletop_obs(*gripper_, blocks_, obs);
}

void TabletopEnv::require_running(const char* what) const {
  if (!world_) throw siglab::sdk::Error(SIGLAB_E_BAD_STATE, name_ + ": " + what + " before reset");
  if (done_) throw siglab::sdk::Error(SIGLAB_E_BAD_STATE, name_ + ": " + what + " after the episode ended");
}

siglab::sdk::StepResult TabletopEnv::step(std::span<const float> act, std::span<float> next_obs) {
  require_running("step");
  std::array<double, 8> a{};
  for (uint32_t i = 0; i < task_.act_dim; ++i) a[i] = std::clamp(static_cast<double>(act[i]), -1.0, 1.0);
  Vec3 next = target_, lo, hi;
  for (int i = 0; i < 3; ++i) {
    if (i < task_.move_axes) next[i] += task_.move_scale * a[i];
    lo[i] = task_.palm_start[i] + task_.low[i];
    hi[i] = task_.palm_start[i] + task_.high[i];
  }
  next = clip(next, lo, hi);
  apply_rest(std::span<const double>(a.data(), task_.act_dim));
  run_control_step(*world_, *gripper_, target_, next, substeps_, dt_);
  target_ = next;
  ++steps_;
  bool finite = gripper_->finite();
  for (const Box& b : blocks_) finite = finite && finite_state(b.body);
  if (!finite) {
    done_ = true;
    throw siglab::sdk::Error(SIGLAB_E_NUMERIC, name_ + ": the simulation diverged (non-finite state); reset the episode");
  }
  write_tabletop_obs(*gripper_, blocks_, next_obs);
  siglab::sdk::StepResult r = score();
  r.truncated = !r.terminated && steps_ >= horizon_;
  done_ = r.terminated || r.truncated;
  return r;
}

std::vector<uint8_t> TabletopEnv::save_state() const {
  StateWriter out;
  out.put(task_.magic);
  out.put(static_cast<uint8_t>(world_ ? 1 : 0));
  if (world_) {
    out.put(steps_);
    out.put(static_cast<uint8_t>(done_));
    out.put(target_);
    out.put(rng_);
    out.put(world_->rand_state());
    for (const Box& b : blocks_) out.put(body_state(b.body));
    gripper_->save(out);
    save_rest(out);
  }
  return out.take();
}

void TabletopEnv::load_state(std::span<const uint8_t> bytes) {
  StateReader in(bytes, task_.name);
  if (in.get<uint32_t>() != task_.magic)
    throw siglab::sdk::Error(SIGLAB_E_INVALID_ARGUMENT, name_ + " state: not a checkpoint of " + name_);
  if (in.get<uint8_t>() == 0) {
    in.finish();
    gripper_.reset();
    world_.reset();
    return;
  }
  const auto steps = in.get<uint32_t>();
  const bool done = in.get<uint8_t>() != 0;
  const auto target = in.get<Vec3>();
  const auto rng = in.get<siglab::sdk::Rng>();
  const auto rand_state = in.get<unsigned long>();
  std::array<BodyState, 3> blocks;
  for (auto& b : blocks) b = in.get<BodyState>();
  build_for_load();
  for (int i = 0; i < 3; ++i) set_body_state(blocks_[i].body, blocks[i]);
  gripper_->load(in);
  load_rest(in);
  in.finish();
  world_->set_rand_state(rand_state);
  steps_ = steps;
  done_ = done;
  target_ = target;
  rng_ = rng;
}

void TabletopEnv::scene(std::vector<siglab_scene_shape>& out) const {
  if (world_) collect_scene(*world_, out);
}

}  // namespace odekit
