#include "odekit/bodies.hpp"

#include <cmath>

namespace odekit {

dGeomID add_static_box(World& world, const Vec3& size, const Vec3& centre, double mu) {
  dGeomID g = dCreateBox(world.space(), size[0], size[1], size[2]);
  dGeomSetPosition(g, centre[0], centre[1], centre[2]);
  world.register_geom(g, kStatic, kObject, mu);
  return g;
}

dGeomID add_table(World& world, double length_x, double width_y, double thickness, double top_z, double mu,
                  double x, double y) {
  return add_static_box(world, {length_x, width_y, thickness}, {x, y, top_z - 0.5 * thickness}, mu);
}

dGeomID add_floor(World& world, double height, double mu) {
  dGeomID g = dCreatePlane(world.space(), 0, 0, 1, height);
  world.register_geom(g, kStatic, kObject, mu);
  return g;
}

void add_walls(World& world, double half_x, double half_y, double height, double thickness, double floor_z,
               double mu) {
  const double z = floor_z + 0.5 * height, t = thickness;
  add_static_box(world, {2 * half_x + 2 * t, t, height}, {0, half_y + 0.5 * t, z}, mu);
  add_static_box(world, {2 * half_x + 2 * t, t, height}, {0, -half_y - 0.5 * t, z}, mu);
  add_static_box(world, {t, 2 * half_y, height}, {half_x + 0.5 * t, 0, z}, mu);
  add_static_box(world, {t, 2 * half_y, height}, {-half_x - 0.5 * t, 0, z}, mu);
}

Box add_box(World& world, const Vec3& size, double mass, const Vec3& centre, double mu, const Quat& q) {
  Box b;
  b.body = world.create_body();
  dMass m;
  dMassSetBoxTotal(&m, mass, size[0], size[1], size[2]);
  dBodySetMass(b.body, &m);
  dBodySetPosition(b.body, centre[0], centre[1], centre[2]);
  const dQuaternion dq = {q[0], q[1], q[2], q[3]};
  dBodySetQuaternion(b.body, dq);
  b.geom = dCreateBox(world.space(), size[0], size[1], size[2]);
  dGeomSetBody(b.geom, b.body);
  world.register_geom(b.geom, kObject, kStatic | kGripper | kObject, mu);
  return b;
}

Vec3 position(dBodyID body) {
  const dReal* p = dBodyGetPosition(body);
  return {p[0], p[1], p[2]};
}

Quat orientation(dBodyID body) {
  const dReal* q = dBodyGetQuaternion(body);
  return {q[0], q[1], q[2], q[3]};
}

void write_pose(dBodyID body, std::span<float> out) {
  const dReal* p = dBodyGetPosition(body);
  const dReal* q = dBodyGetQuaternion(body);
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(p[i]);
  for (int i = 0; i < 4; ++i) out[3 + i] = static_cast<float>(q[i]);
}

BodyState body_state(dBodyID body) {
  BodyState s;
  const dReal* v = dBodyGetLinearVel(body);
  const dReal* w = dBodyGetAngularVel(body);
  s.pos = position(body);
  s.quat = orientation(body);
  s.lin_vel = {v[0], v[1], v[2]};
  s.ang_vel = {w[0], w[1], w[2]};
  return s;
}

void set_body_state(dBodyID body, const BodyState& s) {
  dBodySetPosition(body, s.pos[0], s.pos[1], s.pos[2]);
  const dQuaternion q = {s.quat[0], s.quat[1], s.quat[2], s.quat[3]};
  dBodySetQuaternion(body, q);
  dBodySetLinearVel(body, s.lin_vel[0], s.lin_vel[1], s.lin_vel[2]);
  dBodySetAngularVel(body, s.ang_vel[0], s.ang_vel[1], s.ang_vel[2]);
}

bool finite_state(dBodyID body) {
  const dReal* arrays[] = {dBodyGetPosition(body), dBodyGetLinearVel(body), dBodyGetAngularVel(body)};
  for (const dReal* a : arrays)
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(a[i])) return false;
  const dReal* q = dBodyGetQuaternion(body);
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(q[i])) return false;
  return true;
}

}  // namespace odekit
