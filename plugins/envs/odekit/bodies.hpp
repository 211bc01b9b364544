// odekit: boxes, tables and walls, and reading poses into observation vectors.
// Sizes are full edge lengths [m] (as dCreateBox takes them); positions are box centres.
#pragma once

#include "odekit/world.hpp"

#include <array>
#include <span>

namespace odekit {

using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;  // (w, x, y, z), ODE's order

// A free rigid box.
struct Box {
  dBodyID body = nullptr;
  dGeomID geom = nullptr;
};

// A static box (no body): collides with kObject geoms only.
dGeomID add_static_box(World& world, const Vec3& size, const Vec3& centre, double mu);

// A table whose top face is at height top_z, centred at (x, y).
dGeomID add_table(World& world, double length_x, double width_y, double thickness, double top_z, double mu,
                  double x = 0.0, double y = 0.0);

// An infinite plane z = height (static, collides with kObject). Box-plane collision is several
// times cheaper than box-box; a table bounded by walls behaves the same.
dGeomID add_floor(World& world, double height, double mu);

// Four walls of the given height standing on z = floor_z around the rectangle
// [-half_x, half_x] x [-half_y, half_y] (inner faces on its edges).
void add_walls(World& world, double half_x, double half_y, double height, double thickness, double floor_z,
               double mu);

// A dynamic box of uniform density and the given mass, in category kObject.
Box add_box(World& world, const Vec3& size, double mass, const Vec3& centre, double mu,
            const Quat& orientation = {1, 0, 0, 0});

Vec3 position(dBodyID body);
Quat orientation(dBodyID body);

// Writes [x, y, z, qw, qx, qy, qz] of body into out[0..7).
void write_pose(dBodyID body, std::span<float> out);

// Full dynamic state of a body, for caching a settled scene or saving state.
struct BodyState {
  Vec3 pos;
  Quat quat;
  Vec3 lin_vel;
  Vec3 ang_vel;
};
BodyState body_state(dBodyID body);
void set_body_state(dBodyID body, const BodyState& s);

// True if every coordinate of the body's state is finite.
bool finite_state(dBodyID body);

}  // namespace odekit
