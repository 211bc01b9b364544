// Push and Extraction under 10,000 uniform random steps each: the force-limited palm cannot crush
// blocks (no lasting deep contact, no block faster than the palm or a fall can make it, no LCP
// failure left unrepaired), and the palm, its orientation and the fingers stay within their
// documented limits.
#include "env_harness.hpp"
#include "extraction.hpp"
#include "push.hpp"

#include <odekit/ode_runtime.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using siglab::envs::Extraction;
using siglab::envs::Push;
using siglab::test::default_context;

namespace {


double norm(const dReal* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// Deepest contact of each block with any other geom of the world (another block, a wall, the
// table, a finger) [m].
std::vector<double> deepest_contacts(odekit::World& world, std::span<const odekit::Box> blocks) {
  std::vector<double> deepest(blocks.size(), 0.0);
  dContactGeom contacts[8];
  const int n = dSpaceGetNumGeoms(world.space());
  for (size_t j = 0; j < blocks.size(); ++j)
    for (int i = 0; i < n; ++i) {
      dGeomID other = dSpaceGetGeom(world.space(), i);
      if (other == blocks[j].geom) continue;
      const int k = dCollide(blocks[j].geom, other, 8, contacts, sizeof(dContactGeom));
      for (int c = 0; c < k; ++c) deepest[j] = std::max(deepest[j], static_cast<double>(contacts[c].depth));
    }
  return deepest;
}

struct Extremes {
  double block_speed = 0.0;   // largest linear speed of any block after a step [m/s]
  double contact_depth = 0.0; // deepest block contact after a step [m]
  // Deepest contact that lasted: the smaller of a block's deepest contacts after two consecutive
  // steps (0.1 s apart) [m]. An impact (a toppled block hitting the table at 2 m/s goes up to a
  // centimetre in for a substep) is resolved within a few substeps; a crushed block stays in.
  double lasting_depth = 0.0;
  uint64_t lcp_redos = 0;     // substeps redone after a failed LCP
  odekit::Vec3 palm_low{1e9, 1e9, 1e9}, palm_high{-1e9, -1e9, -1e9};  // palm offset from its start [m]
  double palm_turn = 0.0;     // largest palm rotation angle [rad]
  double finger_low = 1e9, finger_high = -1e9;  // finger travel [m]
  int episodes = 0;
};

template <class Task>
Extremes random_play(Task& env, int steps, uint64_t seed) {
  const siglab::sdk::EnvSpec spec = env.spec();
  std::vector<float> obs(spec.obs_dim), act(spec.act_dim);
  siglab::sdk::Rng rng(seed);
  Extremes e;
  env.reset(seed, obs);
  std::vector<double> previous(env.blocks().size(), 0.0);
  for (int t = 0; t < steps; ++t) {
    for (float& a : act) a = static_cast<float>(rng.uniform(-1.0, 1.0));
    const siglab::sdk::StepResult r = env.step(act, obs);
    for (const odekit::Box& b : env.blocks()) e.block_speed = std::max(e.block_speed, norm(dBodyGetLinearVel(b.body)));
    const std::vector<double> depth = deepest_contacts(env.world(), env.blocks());
    for (size_t j = 0; j < depth.size(); ++j) {
      e.contact_depth = std::max(e.contact_depth, depth[j]);
      e.lasting_depth = std::max(e.lasting_depth, std::min(depth[j], previous[j]));
    }
    previous = depth;
    const odekit::Gripper& g = env.gripper();
    const odekit::Vec3 p = g.palm_offset();
    for (int i = 0; i < 3; ++i) {
      e.palm_low[i] = std::min(e.palm_low[i], p[i]);
      e.palm_high[i] = std::max(e.palm_high[i], p[i]);
    }
    const dReal* q = dBodyGetQuaternion(g.palm_body());
    e.palm_turn = std::max(e.palm_turn, 2.0 * std::acos(std::min(1.0, std::abs(static_cast<double>(q[0])))));
    for (int i = 0; i < 2; ++i) {
      e.finger_low = std::min(e.finger_low, g.finger(i));
      e.finger_high = std::max(e.finger_high, g.finger(i));
    }
    if (r.terminated || r.truncated) {
      e.lcp_redos += env.world().lcp_redos();
      std::fill(previous.begin(), previous.end(), 0.0);
      ++e.episodes;
      env.reset(seed + e.episodes, obs);
    }
  }
  e.lcp_redos += env.world().lcp_redos();
  return e;
}

void report(const char* task, const Extremes& e) {
  WARN(task << ": " << e.episodes << " episodes; block speed max " << e.block_speed << " m/s, contact depth max "
            << e.contact_depth * 1e3 << " mm (lasting " << e.lasting_depth * 1e3 << " mm), " << e.lcp_redos
            << " substeps redone after a failed LCP, palm offset x [" << e.palm_low[0] << ", " << e.palm_high[0] << "] y ["
            << e.palm_low[1] << ", " << e.palm_high[1] << "] z [" << e.palm_low[2] << ", " << e.palm_high[2]
            << "], palm turn max " << e.palm_turn << " rad, fingers [" << e.finger_low * 1e3 << ", "
            << e.finger_high * 1e3 << "] mm");
}

// Tolerances. Lasting depth: the contacts' allowed penetration is the 1 mm surface layer; with the
// kinematic palm a crushed block went 18 mm and more into a wall or its neighbour. Position limits: 1 mm past the clip box (the palm follows its clipped target
// and only a contact can push it further, against its motor).
constexpr double kDepthTol = 0.002, kPalmTol = 0.001, kFingerTol = 0.0005, kTurnTol = 0.01;

void check_palm_box(const Extremes& e, const odekit::Vec3& lo, const odekit::Vec3& hi) {
  for (int i = 0; i < 3; ++i) {
    CHECK(e.palm_low[i] >= lo[i] - kPalmTol);
    CHECK(e.palm_high[i] <= hi[i] + kPalmTol);
  }
  CHECK(e.palm_turn <= kTurnTol);
}

// 10,000 random steps of a fresh Task; checks what holds for both tasks and prints the figures.
template <class Task>
Extremes checked_random_play(uint64_t seed) {
  Task env{default_context()};
  const uint64_t messages = odekit::message_count();
  const Extremes e = random_play(env, 10000, seed);
  report(Task::name, e);
  CHECK(odekit::message_count() == messages);  // no ODE message: every failed LCP was redone
  CHECK(e.lasting_depth <= kDepthTol);
  return e;
}

}  // namespace

TEST_CASE("push under 10,000 random steps: no crushed or ejected block, palm within its box",
          "[ode][push][physics][limits]") {
  const Extremes e = checked_random_play<Push>(7);
  // A pushed block moves with the pusher, at most 0.5 m/s per axis (0.71 m/s diagonally); 10%
  // over that allows for a block spun off the pusher's corner. (Kinematic pusher: 2.1 m/s.)
  CHECK(e.block_speed <= 1.1 * std::sqrt(2.0) * Push::kMoveScale / 0.1);
  check_palm_box(e, {-0.4, -0.4, 0.0}, {0.4, 0.4, 0.0});
  CHECK(e.finger_low == 0.0);  // fixed plates
  CHECK(e.finger_high == 0.0);
}

TEST_CASE("extraction under 10,000 random steps: no crushed or ejected block, palm and fingers within limits",
          "[ode][extraction][physics][limits]") {
  const Extremes e = checked_random_play<Extraction>(11);
  // The palm moves at most 0.2 m/s per axis (0.35 m/s diagonally), but a block knocked over falls
  // faster: its centre drops from 0.12 m to 0.015 m, at most sqrt(2 g 0.105) = 1.44 m/s. The
  // bound is that plus the palm's speed.
  CHECK(e.block_speed <= std::sqrt(2 * 9.81 * (Extraction::kRestZ - 0.5 * Extraction::kBlockSize[0])) +
                             std::sqrt(2.0) * Extraction::kMoveScale / 0.1);
  check_palm_box(e, {-0.4, -0.4, -0.05}, {0.4, 0.4, 0.15});
  CHECK(e.finger_low >= -kFingerTol);
  CHECK(e.finger_high <= Extraction::kTravel + kFingerTol);
}
