// odekit: one ODE world with its collision space, contact group and threading implementation,
// owned RAII-style by one env instance. Reset an episode by building a new World (a few us).
//
// Collision filtering uses ODE's category/collide bits (checked inside dSpaceCollide): every geom
// gets one Category and the set it collides with. Contact surfaces come from per-geom Surface
// records: mu = max(mu1, mu2) (MuJoCo's rule), mode dContactApprox1 | dContactSoftCFM |
// dContactSoftERP, so mu is a Coulomb coefficient and not a force in newtons (ode/src/joints/
// contact.cpp).
#pragma once

#include <siglab/abi/scene.h>
#include <siglab/sdk/context.hpp>

#include <ode/ode.h>

#include <cstdint>
#include <deque>
#include <vector>

namespace odekit {

// Collision categories (bit masks for dGeomSetCategoryBits).
enum Category : unsigned long {
  kStatic = 1u << 0,   // table, walls: geoms without a body
  kGripper = 1u << 1,  // palm and fingers: never with each other; with a static geom only if it accepts kGripper
  kObject = 1u << 2,   // free blocks: collide with everything
};

enum class Solver { kStep, kQuickStep };

struct ContactParams {
  double soft_cfm = 1e-4;  // contact softness (constraint force mixing)
  double soft_erp = 0.2;   // fraction of penetration corrected per step
  int max_contacts = 4;    // per geom pair (at most 8)
};

struct WorldParams {
  double gravity = -9.81;            // along z [m/s^2]
  double cfm = 1e-5;                 // global constraint force mixing
  double erp = 0.2;                  // global error reduction
  double surface_layer = 0.001;      // allowed penetration [m]
  double max_correcting_vel = 1.0;   // cap on the penetration-resolving speed [m/s]
  Solver solver = Solver::kStep;     // dWorldStep: bit-identical and fast for tens of rows
  int quickstep_iterations = 20;     // for Solver::kQuickStep, and for redone substeps
  // dWorldStep's Dantzig LCP now and then gives up on a degenerate contact set (blocks resting in
  // face contact with each other and the table): "LCP internal error, s <= 0", and the contact
  // forces it had not reached are zero for that substep. With this set, such a substep is redone
  // from the bodies' saved states with dWorldQuickStep, which cannot fail that way. Needs every
  // body of the world made by World::create_body (they are the ones saved).
  bool redo_failed_lcp = false;
  ContactParams contact;
};

// Per-geom contact properties, reached through dGeomGetData.
struct Surface {
  double mu = 1.0;                          // Coulomb friction coefficient
  int32_t role = SIGLAB_SCENE_ROLE_FIXTURE; // what the geom is, for the scene extension
};

class World {
 public:
  explicit World(const WorldParams& params = {}, const siglab::sdk::Host* host = nullptr);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  dWorldID id() const { return world_; }
  dSpaceID space() const { return space_; }
  const WorldParams& params() const { return params_; }

  // A new body in this world (dBodyCreate), remembered for redone substeps.
  dBodyID create_body();
  // Gives geom its collision category, the categories it collides with, and friction.
  // Its scene role follows from the category (static: fixture, gripper: robot, else object).
  void register_geom(dGeomID geom, unsigned long category, unsigned long collides, double mu);
  // Overrides the scene role of a registered geom (SIGLAB_SCENE_ROLE_*).
  static void set_role(dGeomID geom, int32_t role);
  // Shapes drawn but not simulated (the visible slab under a plane floor).
  void add_visual(const siglab_scene_shape& shape) { visuals_.push_back(shape); }
  const std::vector<siglab_scene_shape>& visuals() const { return visuals_; }

  // One physics step: collide, solve (dWorldStep or dWorldQuickStep), drop the contacts.
  // An ODE error thrown from inside marks the world broken and propagates.
  void step(double dt);
  // Contacts made in the last step (diagnostics).
  int last_contacts() const { return last_contacts_; }
  // Substeps redone with dWorldQuickStep since the world was built (redo_failed_lcp).
  uint64_t lcp_redos() const { return lcp_redos_; }
  bool broken() const { return broken_; }

  // Seeds the dRand stream dWorldQuickStep draws from to shuffle constraints (dWorldStep draws
  // nothing). ODE's seed is process-global, so the world keeps its own copy and swaps it in
  // around each QuickStep: instances stepped alternately on one thread then do not disturb each
  // other. Concurrent QuickStep worlds in several threads still race on it (use dWorldStep).
  // Call at every reset; it also sets ODE's global seed.
  void seed_rand(uint64_t seed);
  // The world's dRand stream position, for checkpoints.
  unsigned long rand_state() const { return rand_seed_; }
  void set_rand_state(unsigned long state) { rand_seed_ = state; }

 private:
  static void near_callback(void* data, dGeomID a, dGeomID b);
  int quick_step(double dt);
  int step_redoing_failed_lcp(double dt);

  WorldParams params_;
  const siglab::sdk::Host* host_;
  dThreadingImplementationID threading_ = nullptr;
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  std::deque<Surface> surfaces_;  // stable addresses for dGeomSetData
  std::vector<siglab_scene_shape> visuals_;
  std::vector<dBodyID> bodies_;       // made by create_body
  std::vector<dReal> saved_;          // their states before a substep (13 values each)
  uint64_t lcp_redos_ = 0;
  unsigned long rand_seed_ = 0;
  int last_contacts_ = 0;
  bool broken_ = false;
};

}  // namespace odekit
