// Push: push three blocks off the line, one after the other, with a planar pusher (MCAC's Push
// with the "denser" -3..0 reward, docs/tasks.md; rebuilt on ODE, deviations in docs/tasks.md).
#pragma once

#include <odekit/tabletop_env.hpp>

#include <array>
#include <optional>

namespace siglab::envs {

class Push final : public odekit::TabletopEnv {
 public:
  static constexpr const char* name = "push";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description =
      "Push three blocks off the line in order (MCAC Push) on ODE: obs 27, act 2, horizon 150, rewards {-3,-2,-1,0}";
  static const char* const config_schema;  // odekit::kTabletopConfigSchema, horizon 150

  // Geometry [m] (world frame: table top at z = 0, pushing along -y).
  static constexpr std::array<double, 3> kBlockSize{0.08, 0.08, 0.12};
  static constexpr double kBlockMass = 0.5, kBlockMu = 0.6;
  static constexpr std::array<double, 3> kBlockX{-0.05, 0.0, 0.05};
  static constexpr double kBlockY = -0.03;
  static constexpr std::array<double, 3> kPalmStart{0.0, 0.3, 0.05};
  static constexpr double kFingerOffsetY = -0.08, kFingerLength = 0.2;
  static constexpr double kMoveScale = 0.05;  // action units [m]
  // Force limit of the pusher's drive per axis [N]: pushing all three blocks takes 8.8 N of
  // friction, a full reversal of the free pusher 10 N; it cannot crush a block into a wall.
  static constexpr double kPusherForce = 30.0;

  explicit Push(const sdk::Context& ctx);

  void demo_act(std::span<float> act) override;

  // A block counts as done when |y| > 0.075 and |x| < 0.2.
  static bool block_done(const odekit::Vec3& p);
  int blocks_done() const;
  // y of the pusher's front end (its -y tip), world frame.
  double tip_y() const;

 private:
  void task_spec(sdk::EnvSpec& s) const override;
  void build_episode() override;
  void build_for_load() override { build_scene(world_params(), 0.0); }
  sdk::StepResult score() const override;
  // The expert's current block.
  void save_rest(odekit::StateWriter& out) const override { out.put(expert_block_); }
  void load_rest(odekit::StateReader& in) override;
  void build_scene(const odekit::WorldParams& params, double inflate);

  std::optional<std::array<odekit::BodyState, 3>> settled_;  // the blocks after the settling phase
  int expert_block_ = 0;
};

}  // namespace siglab::envs
