#include "odekit/arm_env.hpp"

#include <algorithm>

namespace odekit {

ArmEnv::ArmEnv(const siglab::sdk::Context& ctx, const char* task, uint32_t obs_dim)
    : host_(ctx.host()), task_(task), obs_dim_(obs_dim), config_(read_arm_task_config(ctx.config(), task)) {}

ArmEnv::~ArmEnv() {
  arm_.reset();
  world_.reset();
}

siglab::sdk::EnvSpec ArmEnv::spec() const {
  siglab::sdk::EnvSpec s;
  s.obs_dim = obs_dim_;
  s.act_dim = 7;
  s.horizon = config_.horizon;
  s.act_low.assign(7, -1.0f);
  s.act_high.assign(7, 1.0f);
  s.reward_levels = {-1.0f, 0.0f};
  s.level_terminal = {0, 1};
  s.level_success = {0, 1};
  s.has_demonstrator = true;
  s.demo_episodes = 100;  // the MCAC paper's count for this task (Wilcox et al. 2022)
  s.control_dt = config_.substeps * config_.dt;
  // Proprio (the last 32): cos(q), sin(q), q' (held within the speed limits by odekit/stops, up
  // to float rounding: 1e-3 of margin), the TCP position (tcp_box()), its quaternion, the finger
  // openings (held in [0, 0.04]) and their speeds (servoed at 0.2 m/s at most; 0.5 leaves room
  // for contacts). The task bounds its object part (bound_object_obs).
  const uint32_t proprio = obs_dim_ - 32;
  s.bound_obs(proprio, 14, -1.0f, 1.0f);
  using panda::kDof, panda::kMaxSpeed, panda::kFingerTravel;
  for (uint32_t j = 0; j < kDof; ++j)
    s.bound_obs(proprio + 14 + j, 1, -float(kMaxSpeed[j]) - 1e-3f, float(kMaxSpeed[j]) + 1e-3f);
  bound_point(s, proprio + 21, tcp_box());
  s.bound_obs(proprio + 24, 4, -1.0f, 1.0f);
  s.bound_obs(proprio + 28, 2, -1e-4f, float(kFingerTravel) + 1e-4f);
  s.bound_obs(proprio + 30, 2, -2.0f, 2.0f);
  bound_object_obs(s);
  return s;
}

Workspace ArmEnv::tcp_box() const { return widened(workspace(), kTcpSlack); }

void ArmEnv::make_world() { world_ = std::make_unique<World>(world_params_, &host_); }

ArmParams ArmEnv::arm_params(const Vec3& tcp_start) const {
  ArmParams p;
  p.base = mount_base(tcp_start);
  p.finger_force = config_.finger_force;
  return p;
}

void ArmEnv::reset(uint64_t seed, std::span<float> obs) {
  rng_.reseed(seed);
  const panda::Joints q = sample_start_posture(rng_);
  arm_.reset();
  build(q);
  world_->seed_rand(seed);
  steps_ = 0;
  done_ = false;
  observe(obs);
}

void ArmEnv::require_running(const char* what) const {
  if (!world_) throw siglab::sdk::Error(SIGLAB_E_BAD_STATE, task_ + ": " + what + " before reset");
  if (done_) throw siglab::sdk::Error(SIGLAB_E_BAD_STATE, task_ + ": " + what + " after the episode ended");
}

siglab::sdk::StepResult ArmEnv::step(std::span<const float> act, std::span<float> next_obs) {
  require_running("step");
  float a[7];
  for (int i = 0; i < 7; ++i) a[i] = std::clamp(act[i], -1.0f, 1.0f);
  apply_arm_action(*arm_, a, workspace());
  run_arm_step(*world_, *arm_, config_.substeps, config_.dt, [this] { before_substep(); }, [this] { after_substep(); });
  ++steps_;
  if (!arm_->finite() || !objects_finite()) {
    done_ = true;
    throw siglab::sdk::Error(SIGLAB_E_NUMERIC, task_ + ": the simulation diverged (non-finite state); reset the episode");
  }
  observe(next_obs);
  siglab::sdk::StepResult r;
  r.success = success();
  r.reward = r.success ? 0.0f : -1.0f;
  r.terminated = r.success;
  r.truncated = !r.terminated && steps_ >= config_.horizon;
  done_ = r.terminated || r.truncated;
  return r;
}

void ArmEnv::save_header(StateWriter& out, uint32_t magic) const {
  out.put(magic);
  out.put(static_cast<uint8_t>(world_ ? 1 : 0));
  if (!world_) return;
  out.put(steps_);
  out.put(static_cast<uint8_t>(done_));
  out.put(rng_);
  out.put(world_->rand_state());
}

bool ArmEnv::load_header(StateReader& in, uint32_t magic) {
  if (in.get<uint32_t>() != magic)
    throw siglab::sdk::Error(SIGLAB_E_INVALID_ARGUMENT, task_ + " state: not a " + task_ + " checkpoint");
  if (in.get<uint8_t>() == 0) {
    in.finish();
    arm_.reset();
    world_.reset();
    return false;
  }
  steps_ = in.get<uint32_t>();
  done_ = in.get<uint8_t>() != 0;
  rng_ = in.get<siglab::sdk::Rng>();
  loaded_rand_ = in.get<unsigned long>();
  return true;
}

void ArmEnv::finish_load() { world_->set_rand_state(loaded_rand_); }

void ArmEnv::scene(std::vector<siglab_scene_shape>& out) const {
  if (world_) collect_scene(*world_, out);
}

}  // namespace odekit
