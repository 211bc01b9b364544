// odekit: the part of an arm task (Lift, Door) that is the same in each: the spec's shared fields,
// reset (start posture, world), the control step with its checks and the sparse reward, the
// scene extension and the checkpoint header. A task builds its scene, observes, and says when it
// has succeeded.
#pragma once

#include "odekit/arm_task.hpp"
#include "odekit/scene.hpp"

#include <siglab/sdk/components.hpp>

#include <memory>
#include <string>

namespace odekit {

class ArmEnv : public siglab::sdk::Env {
 public:
  // task: the name in error messages; obs_dim: the task's observation size.
  ArmEnv(const siglab::sdk::Context& ctx, const char* task, uint32_t obs_dim);
  ~ArmEnv() override;

  // Act 7 in [-1, 1], rewards {-1, 0} with 0 terminal and success, a demonstrator.
  siglab::sdk::EnvSpec spec() const override;
  void reset(uint64_t seed, std::span<float> obs) override;
  // Reward -1, or 0 and terminated once success() holds after the step.
  siglab::sdk::StepResult step(std::span<const float> act, std::span<float> next_obs) override;
  const void* extension(const char* id) const override { return scene_.get(id); }

  // For tests: the scene after reset.
  World& world() { return *world_; }
  Arm& arm() { return *arm_; }
  const ArmTaskConfig& config() const { return config_; }

 protected:
  // Draws the task's randomness from rng() and builds the world (make_world) and the arm at q.
  virtual void build(const panda::Joints& q) = 0;
  virtual void observe(std::span<float> obs) const = 0;
  virtual bool success() const = 0;
  // True if the task's own bodies are all finite.
  virtual bool objects_finite() const = 0;
  // Task mechanisms run before every physics substep, and after it (once the arm's limits hold).
  virtual void before_substep() {}
  virtual void after_substep() {}
  virtual const Workspace& workspace() const = 0;
  // Declares the bounds of the task's object part (entries before the proprio), loose but
  // physical, so that a model's imagined states cannot run away (SIG and MBPO clamp to them).
  virtual void bound_object_obs(siglab::sdk::EnvSpec& s) const = 0;
  // Where the TCP can be: the workspace (its target box) widened by kTcpSlack for lag and contact.
  Workspace tcp_box() const;
  static constexpr double kTcpSlack = 0.2;  // [m]

  // Throws SIGLAB_E_BAD_STATE before reset or after the episode ended.
  void require_running(const char* what) const;
  // A fresh world (the arm must be reset first: it lives in the old one).
  void make_world();
  // Arm parameters with the base mounted so the start posture puts the TCP at tcp_start.
  ArmParams arm_params(const Vec3& tcp_start) const;
  siglab::sdk::Rng& rng() { return rng_; }
  // Checkpoint header: magic, whether an episode exists, and the counters, RNG and dRand state.
  // load_header returns false for an empty checkpoint (then world and arm are dropped).
  void save_header(StateWriter& out, uint32_t magic) const;
  bool load_header(StateReader& in, uint32_t magic);
  // After a task's load_state rebuilt its scene: restores what load_header read.
  void finish_load();

  std::unique_ptr<World> world_;
  std::unique_ptr<Arm> arm_;

 private:
  void scene(std::vector<siglab_scene_shape>& out) const;

  siglab::sdk::Host host_;
  std::string task_;
  uint32_t obs_dim_;
  ArmTaskConfig config_;
  WorldParams world_params_;
  siglab::sdk::Rng rng_;
  uint32_t steps_ = 0;
  bool done_ = false;
  unsigned long loaded_rand_ = 0;
  SceneExtension scene_{[this](std::vector<siglab_scene_shape>& out) { scene(out); }};
};

}  // namespace odekit
