// odekit: what the table-top tasks (Extraction, Push) share: the scene frame, the control step of
// the position-controlled gripper, and the 27-value observation layout.
//
// Scene frame: z up, table top at z = 0, walls around the table; the gripper approaches along -y.
#pragma once

#include "odekit/gripper.hpp"

#include <siglab/sdk/types.hpp>

#include <span>

namespace odekit {

// Table top z = 0 (an ODE plane: nothing can leave the walled area, and box-plane contacts are
// cheaper than box-box), walls of `wall_height` on the edges of [-half_x, half_x] x [-half_y, half_y]. Table and walls get friction `mu` (pairs use the larger of the two coefficients, so a
// low value here lets the blocks' own coefficient decide).
void add_table_with_walls(World& world, double half_x, double half_y, double wall_height, double mu);

// One control step of `substeps` physics steps of `dt`: the palm target moves linearly from
// `from` to `to` (as MuJoCo's interpolated position servos did in the original tasks), and the
// force-limited palm lands exactly on each intermediate point unless something holds it back.
void run_control_step(World& world, Gripper& gripper, const Vec3& from, const Vec3& to, int substeps, double dt);

// Observation: gripper [x, y, z, yaw, finger0, finger1] relative to its start (yaw is always 0:
// the palm does not turn; fingers are closing travel in m), then [x, y, z, qw, qx, qy, qz] of each
// block in the world frame. out.size() must be 6 + 7 * blocks.size().
void write_tabletop_obs(const Gripper& gripper, std::span<const Box> blocks, std::span<float> out);

// The bounds of that layout, loose but physical, so that a model's imagined states (SIG, MBPO
// clamp to them) cannot run away: the palm offset within its target limits (palm_low, palm_high,
// relative to its start) plus 5 cm of lag or overshoot; the unused entry and the fingers within
// [-1, 1] and [-0.01, 0.05] m; each block's position within 1 m of the table's centre in x and y
// (the walled table is +-0.6 x +-0.45; a carried block can leave it over a wall) and between
// -0.05 and 0.6 m in z (the palm reaches 0.25 m); each quaternion entry in [-1, 1].
void bound_tabletop_obs(siglab::sdk::EnvSpec& spec, uint32_t blocks, const Vec3& palm_low, const Vec3& palm_high);

// Clips v to [lo, hi] per coordinate.
Vec3 clip(const Vec3& v, const Vec3& lo, const Vec3& hi);

}  // namespace odekit
