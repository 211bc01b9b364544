// Extraction: lift the red (middle) block out of a row of three tall blocks with a parallel
// gripper (MCAC's ObjExtraction, docs/tasks.md; rebuilt on ODE, deviations in docs/tasks.md).
#pragma once

#include <odekit/tabletop_env.hpp>

#include <array>

namespace siglab::envs {

class Extraction final : public odekit::TabletopEnv {
 public:
  static constexpr const char* name = "extraction";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description =
      "Lift the red block out of three (MCAC Extraction) on ODE: obs 27, act 4, horizon 50, rewards {-1,0}";
  static const char* const config_schema;  // odekit::kTabletopConfigSchema and finger_force

  // Geometry [m] (world frame: table top at z = 0, approach along -y).
  static constexpr std::array<double, 3> kBlockSize{0.03, 0.06, 0.24};  // along row, across, tall
  static constexpr double kBlockMass = 0.5, kBlockMu = 1.0;
  static constexpr double kRestZ = 0.12;       // block centre resting on the table
  static constexpr double kLiftSuccess = 0.03;  // red block this far above kRestZ = success
  static constexpr double kSpacing = 0.05;     // neighbours' centres either side of the red one
  static constexpr std::array<double, 3> kPalmStart{0.0, 0.2, 0.10};
  static constexpr double kJawOffsetY = -0.08;  // finger centres relative to the palm
  static constexpr double kOpenGap = 0.047, kTravel = 0.021;
  static constexpr double kMoveScale = 0.02, kFingerScale = 0.1;  // action units [m]
  // Force limit of the palm's drive per axis [N]: lifting the red block and the fingers takes
  // 5.9 N; the palm cannot crush a block into the table, a wall or its neighbours.
  static constexpr double kPalmForce = 30.0;

  explicit Extraction(const sdk::Context& ctx);

  void demo_act(std::span<float> act) override;

 private:
  void task_spec(sdk::EnvSpec& s) const override;
  void build_episode() override;
  void build_for_load() override { build_scene(0.0, -0.1); }
  // a[3]: the fingers' closing target.
  void apply_rest(std::span<const double> a) override;
  sdk::StepResult score() const override;
  void build_scene(double red_x, double row_y);

  double finger_force_;
};

}  // namespace siglab::envs
