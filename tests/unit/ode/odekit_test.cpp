// The ODE toolkit: error routing, world ownership, and the physics the tasks rely on.
#include <odekit/bodies.hpp>
#include <odekit/gripper.hpp>
#include <odekit/ode_runtime.hpp>
#include <odekit/tabletop.hpp>
#include <odekit/world.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <thread>

TEST_CASE("odekit: ODE assertions become siglab errors instead of aborting", "[ode][odekit]") {
  odekit::World world;
  dGeomID box = dCreateBox(world.space(), 1, 1, 1);
  try {
    dGeomBoxSetLengths(box, -1, 1, 1);
    FAIL("ODE accepted a negative box length");
  } catch (const siglab::sdk::Error& e) {
    CHECK(e.status() == SIGLAB_E_INTERNAL);
    CHECK_THAT(std::string(e.what()), Catch::Contains("dGeomBoxSetLengths"));
  }
  // ODE still works afterwards.
  dGeomBoxSetLengths(box, 0.5, 0.5, 0.5);
  dVector3 l;
  dGeomBoxGetLengths(box, l);
  CHECK(l[0] == 0.5);
  CHECK_THAT(std::string(odekit::configuration()), Catch::Contains("ODE_double_precision"));
}

TEST_CASE("odekit: a block released above the table falls and comes to rest on it", "[ode][odekit][physics]") {
  odekit::World world;
  odekit::add_table(world, 1.0, 1.0, 0.02, 0.0, 0.5);
  const odekit::Box b = odekit::add_box(world, {0.05, 0.05, 0.05}, 0.1, {0.0, 0.0, 0.3}, 1.0);
  double lowest = 1.0;
  for (int k = 0; k < 1000; ++k) {  // 2 s at 2 ms
    world.step(0.002);
    lowest = std::min(lowest, odekit::position(b.body)[2]);
  }
  const odekit::Vec3 p = odekit::position(b.body);
  const odekit::BodyState s = odekit::body_state(b.body);
  CHECK(p[2] == Approx(0.025).margin(0.002));  // half its height above the table top
  CHECK(lowest > 0.02);                         // never fell through
  CHECK(std::hypot(s.lin_vel[0], s.lin_vel[1], s.lin_vel[2]) < 1e-3);
  CHECK(std::abs(p[0]) < 1e-6);
  CHECK(std::abs(p[1]) < 1e-6);
  CHECK(odekit::orientation(b.body)[0] == Approx(1.0).margin(1e-9));
}

namespace {
uint64_t drop_hash() {
  odekit::World world;
  odekit::add_table(world, 1.0, 1.0, 0.02, 0.0, 0.5);
  const odekit::Box b = odekit::add_box(world, {0.05, 0.1, 0.05}, 0.1, {0.0, 0.0, 0.3}, 1.0, {0.9, 0.3, 0.2, 0.1});
  uint64_t h = 0xcbf29ce484222325ull;
  for (int k = 0; k < 500; ++k) {
    world.step(0.002);
    const dReal* p = dBodyGetPosition(b.body);
    const auto* bytes = reinterpret_cast<const unsigned char*>(p);
    for (size_t i = 0; i < 3 * sizeof(dReal); ++i) h = (h ^ bytes[i]) * 0x100000001b3ull;
  }
  return h;
}
}  // namespace

TEST_CASE("odekit: worlds stepping in two threads agree with one thread", "[ode][odekit][determinism]") {
  const uint64_t serial = drop_hash();
  CHECK(drop_hash() == serial);
  uint64_t h1 = 0, h2 = 0;
  std::thread t1([&] { h1 = drop_hash(); });
  std::thread t2([&] { h2 = drop_hash(); });
  t1.join();
  t2.join();
  CHECK(h1 == serial);
  CHECK(h2 == serial);
}

TEST_CASE("odekit: gripper fingers close to the commanded travel and report it", "[ode][odekit]") {
  odekit::World world;
  odekit::GripperParams p;
  p.start = {0, 0, 0.2};
  p.open_gap = 0.05;
  p.travel = 0.02;
  odekit::Gripper g(world, p);
  CHECK(g.jaw_width() == Approx(0.05).margin(1e-9));
  g.set_finger_target(0.01);
  odekit::run_control_step(world, g, p.start, {0.1, 0.0, 0.2}, 100, 0.002);
  CHECK(g.finger(0) == Approx(0.01).margin(5e-4));
  CHECK(g.finger(1) == Approx(0.01).margin(5e-4));
  CHECK(g.jaw_width() == Approx(0.03).margin(1e-3));
  CHECK(g.palm()[0] == Approx(0.1).margin(1e-9));
  CHECK(g.palm_offset()[0] == Approx(0.1).margin(1e-9));
  g.set_finger_target(1.0);  // clipped to the travel
  odekit::run_control_step(world, g, g.palm(), g.palm(), 100, 0.002);
  CHECK(g.finger(0) == Approx(0.02).margin(5e-4));
}
