// odekit: what the arm tasks (Lift, Door) share: the start posture, the base mount, the 7-dim
// action turned into the arm's targets, one 20 Hz control step, and the demonstrators' action.
//
// Action (spec): a[0..3) TCP position delta in units of 0.05 m, a[3..6) axis-angle orientation
// delta in units of 0.5 rad (world frame, applied on the left), a[6] gripper (-1 open, +1 close).
// The deltas accumulate on the previous target (a zero action holds the pose), clipped to the
// task's workspace box and to at most kMaxLead ahead of the TCP, so a blocked arm does not wind up.
#pragma once

#include "odekit/arm.hpp"

#include <nlohmann/json.hpp>
#include <siglab/sdk/random.hpp>
#include <siglab/sdk/types.hpp>

#include <functional>
#include <span>

namespace odekit {

constexpr double kArmMoveScale = 0.05;  // [m] per action unit
constexpr double kArmTurnScale = 0.5;   // [rad] per action unit
constexpr double kMaxLead = 0.1;        // target at most this far from the TCP [m]
constexpr double kMaxTurnLead = 0.6;    // and turned at most this far from it [rad]

// The arm tasks' config (both take the same keys).
struct ArmTaskConfig {
  uint32_t horizon;     // steps until truncation
  int substeps;         // physics steps per 50 ms control step
  double dt;            // physics step [s]
  double finger_force;  // finger motor limit [N]
};
// Values and ranges from kArmTaskConfigSchema; errors name `task`.
ArmTaskConfig read_arm_task_config(const nlohmann::json& config, const char* task);
inline constexpr const char* kArmTaskConfigSchema = R"json({
    "type": "object", "additionalProperties": false,
    "properties": {
      "horizon": {"type": "integer", "default": 50, "minimum": 1, "maximum": 100000,
                  "description": "steps until the episode is truncated"},
      "substeps": {"type": "integer", "default": 10, "minimum": 1, "maximum": 1000,
                   "description": "physics steps per env step"},
      "physics_dt": {"type": "number", "default": 0.005, "minimum": 0.0005, "maximum": 0.01,
                     "description": "physics step [s]; control_dt = substeps * physics_dt (50 ms by default)"},
      "finger_force": {"type": "number", "default": 20.0, "minimum": 1, "maximum": 200,
                       "description": "force limit of each finger's slider motor [N]"}
    }})json";

// robosuite's start posture plus N(0, 0.02^2) per joint.
panda::Joints sample_start_posture(siglab::sdk::Rng& rng);

// The base position that puts the TCP at `tcp` (world) in the nominal start posture.
Vec3 mount_base(const Vec3& tcp);

struct Workspace {
  Vec3 lo, hi;  // TCP target box, world frame [m]
};

// Observation bounds of three entries from `first`: a point in box b, or the difference a - b of
// points in boxes a and b (each axis from a.lo - b.hi to a.hi - b.lo).
void bound_point(siglab::sdk::EnvSpec& s, uint32_t first, const Workspace& b);
void bound_difference(siglab::sdk::EnvSpec& s, uint32_t first, const Workspace& a, const Workspace& b);
// b widened by m on every side.
Workspace widened(const Workspace& b, double m);

// Applies an action (7 values, already in [-1, 1]) to the arm's pose target and gripper command.
void apply_arm_action(Arm& arm, std::span<const float> act, const Workspace& ws);

// One control step: `substeps` physics steps of dt, the controller run before each, and then
// `before_substep` (task mechanisms that act every substep, such as a latch), if given; after
// each, the arm's limits are held and then `after_substep` runs (the task's own stops), if given.
void run_arm_step(World& world, Arm& arm, int substeps, double dt, const std::function<void()>& before_substep = {},
                  const std::function<void()>& after_substep = {});

// A demonstrator's action: move the TCP toward `goal` (world) at up to `speed` action units per
// axis, turn it toward `orientation`, gripper command `gripper`.
void act_toward(const Arm& arm, const Eigen::Vector3d& goal, const Eigen::Quaterniond& orientation, double gripper,
                std::span<float> act, double speed = 1.0);

}  // namespace odekit
