#include "odekit/tabletop.hpp"

#include "odekit/scene.hpp"

#include <algorithm>

namespace odekit {

void add_table_with_walls(World& world, double half_x, double half_y, double wall_height, double mu) {
  add_floor(world, 0.0, mu);
  world.add_visual(box_shape(SIGLAB_SCENE_ROLE_FIXTURE, {2 * half_x, 2 * half_y, 0.02}, {0, 0, -0.01}));
  add_walls(world, half_x, half_y, wall_height, 0.02, 0.0, mu);
}

void run_control_step(World& world, Gripper& gripper, const Vec3& from, const Vec3& to, int substeps, double dt) {
  for (int k = 1; k <= substeps; ++k) {
    const double alpha = static_cast<double>(k) / substeps;
    const Vec3 p{from[0] + alpha * (to[0] - from[0]), from[1] + alpha * (to[1] - from[1]),
                 from[2] + alpha * (to[2] - from[2])};
    gripper.drive(p, dt);
    world.step(dt);
  }
}

void write_tabletop_obs(const Gripper& gripper, std::span<const Box> blocks, std::span<float> out) {
  const Vec3 p = gripper.palm_offset();
  out[0] = static_cast<float>(p[0]);
  out[1] = static_cast<float>(p[1]);
  out[2] = static_cast<float>(p[2]);
  out[3] = 0.0f;
  out[4] = static_cast<float>(gripper.finger(0));
  out[5] = static_cast<float>(gripper.finger(1));
  for (size_t i = 0; i < blocks.size(); ++i) write_pose(blocks[i].body, out.subspan(6 + 7 * i, 7));
}

Vec3 clip(const Vec3& v, const Vec3& lo, const Vec3& hi) {
  return {std::clamp(v[0], lo[0], hi[0]), std::clamp(v[1], lo[1], hi[1]), std::clamp(v[2], lo[2], hi[2])};
}

void bound_tabletop_obs(siglab::sdk::EnvSpec& spec, uint32_t blocks, const Vec3& palm_low, const Vec3& palm_high) {
  constexpr double kPalmSlack = 0.05;
  for (uint32_t i = 0; i < 3; ++i)
    spec.bound_obs(i, 1, float(palm_low[i] - kPalmSlack), float(palm_high[i] + kPalmSlack));
  spec.bound_obs(3, 1, -1.0f, 1.0f);
  spec.bound_obs(4, 2, -0.01f, 0.05f);
  for (uint32_t b = 0; b < blocks; ++b) {
    const uint32_t at = 6 + 7 * b;
    spec.bound_obs(at, 2, -1.0f, 1.0f);
    spec.bound_obs(at + 2, 1, -0.05f, 0.6f);
    spec.bound_obs(at + 3, 4, -1.0f, 1.0f);
  }
}

}  // namespace odekit
