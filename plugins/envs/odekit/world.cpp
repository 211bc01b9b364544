#include "odekit/world.hpp"

#include "odekit/ode_runtime.hpp"

#include <algorithm>

namespace odekit {

World::World(const WorldParams& params, const siglab::sdk::Host* host) : params_(params), host_(host) {
  ensure_ode();
  install_handlers();
  // Each world gets its own self-threaded implementation: with ODE's single global default,
  // two worlds stepping in two threads abort in ReleaseAJob (measured).
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  world_ = dWorldCreate();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  dWorldSetGravity(world_, 0, 0, params_.gravity);
  dWorldSetCFM(world_, params_.cfm);
  dWorldSetERP(world_, params_.erp);
  dWorldSetContactSurfaceLayer(world_, params_.surface_layer);
  dWorldSetContactMaxCorrectingVel(world_, params_.max_correcting_vel);
  dWorldSetQuickStepNumIterations(world_, params_.quickstep_iterations);
  dWorldSetAutoDisableFlag(world_, 0);  // sleeping bodies would change trajectories
  space_ = dSimpleSpaceCreate(nullptr);  // a handful of geoms: the O(n^2) space is the fastest
  contacts_ = dJointGroupCreate(0);
}

World::~World() {
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);  // destroys the geoms it holds (cleanup mode is on by default)
  dWorldDestroy(world_);  // destroys the bodies and joints
  dThreadingFreeImplementation(threading_);
}

dBodyID World::create_body() {
  dBodyID b = dBodyCreate(world_);
  bodies_.push_back(b);
  return b;
}

void World::register_geom(dGeomID geom, unsigned long category, unsigned long collides, double mu) {
  const int32_t role = category == kStatic    ? SIGLAB_SCENE_ROLE_FIXTURE
                       : category == kGripper ? SIGLAB_SCENE_ROLE_ROBOT
                                              : SIGLAB_SCENE_ROLE_OBJECT;
  surfaces_.push_back(Surface{mu, role});
  dGeomSetData(geom, &surfaces_.back());
  dGeomSetCategoryBits(geom, category);
  dGeomSetCollideBits(geom, collides);
}

void World::set_role(dGeomID geom, int32_t role) {
  if (auto* s = static_cast<Surface*>(dGeomGetData(geom))) s->role = role;
}

void World::near_callback(void* data, dGeomID a, dGeomID b) {
  auto* self = static_cast<World*>(data);
  const dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  if (!ba && !bb) return;
  if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
  // Both sides must accept the pair (dSpaceCollide passes a pair if either side accepts it).
  if (!(dGeomGetCategoryBits(a) & dGeomGetCollideBits(b)) || !(dGeomGetCategoryBits(b) & dGeomGetCollideBits(a)))
    return;
  const ContactParams& cp = self->params_.contact;
  dContact contact[8];
  const int max = std::clamp(cp.max_contacts, 1, 8);
  const int n = dCollide(a, b, max, &contact[0].geom, sizeof(dContact));
  if (n == 0) return;
  const auto* sa = static_cast<const Surface*>(dGeomGetData(a));
  const auto* sb = static_cast<const Surface*>(dGeomGetData(b));
  const double mu = std::max(sa ? sa->mu : 1.0, sb ? sb->mu : 1.0);
  for (int i = 0; i < n; ++i) {
    dSurfaceParameters& s = contact[i].surface;
    s.mode = dContactApprox1 | dContactSoftCFM | dContactSoftERP;
    s.mu = mu;
    s.soft_cfm = cp.soft_cfm;
    s.soft_erp = cp.soft_erp;
    dJointID j = dJointCreateContact(self->world_, self->contacts_, &contact[i]);
    dJointAttach(j, ba, bb);
  }
  self->last_contacts_ += n;
}

void World::step(double dt) {
  if (broken_) throw siglab::sdk::Error(SIGLAB_E_BAD_STATE, "the ODE world failed earlier; reset the episode");
  ensure_ode();
  MessageScope messages(host_);
  try {
    last_contacts_ = 0;
    dSpaceCollide(space_, this, &near_callback);
    const int ok = params_.solver == Solver::kQuickStep ? quick_step(dt)
                   : params_.redo_failed_lcp           ? step_redoing_failed_lcp(dt)
                                                       : dWorldStep(world_, dt);
    dJointGroupEmpty(contacts_);
    if (!ok) throw siglab::sdk::Error(SIGLAB_E_INTERNAL, "ODE step failed (out of memory)");
  } catch (...) {
    broken_ = true;
    throw;
  }
}

int World::quick_step(double dt) {
  dRandSetSeed(rand_seed_);
  const int ok = dWorldQuickStep(world_, dt);
  rand_seed_ = dRandGetSeed();
  return ok;
}

int World::step_redoing_failed_lcp(double dt) {
  // Position, quaternion, linear and angular velocity of every body: all dWorldStep changes
  // (the force accumulators are zero: nothing here adds forces).
  saved_.resize(13 * bodies_.size());
  dReal* s = saved_.data();
  for (dBodyID b : bodies_) {
    const dReal* parts[4] = {dBodyGetPosition(b), dBodyGetQuaternion(b), dBodyGetLinearVel(b), dBodyGetAngularVel(b)};
    s = std::copy_n(parts[0], 3, s);
    s = std::copy_n(parts[1], 4, s);
    s = std::copy_n(parts[2], 3, s);
    s = std::copy_n(parts[3], 3, s);
  }
  LcpFailureWatch watch;
  const int ok = dWorldStep(world_, dt);
  if (!ok || watch.failures() == 0) return ok;
  s = saved_.data();
  for (dBodyID b : bodies_) {
    dBodySetPosition(b, s[0], s[1], s[2]);
    dBodySetQuaternion(b, s + 3);
    dBodySetLinearVel(b, s[7], s[8], s[9]);
    dBodySetAngularVel(b, s[10], s[11], s[12]);
    s += 13;
  }
  ++lcp_redos_;
  return quick_step(dt);  // the contact joints of this substep are still in place
}

void World::seed_rand(uint64_t seed) {
  rand_seed_ = static_cast<unsigned long>(seed ^ (seed >> 32));
  dRandSetSeed(rand_seed_);
}

}  // namespace odekit
