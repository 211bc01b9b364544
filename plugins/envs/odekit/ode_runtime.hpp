// odekit: process- and thread-level ODE set-up, and ODE's error hooks routed into siglab errors.
//
// ODE keeps a few things process-global (odedevs/ode: ode/src/error.cpp, odeinit.cpp, misc.cpp):
// the init counter, the error/debug/message handlers and the dRand seed. This file owns the first
// two; the seed is reset by World::reseed at every episode reset.
#pragma once

#include <siglab/sdk/context.hpp>

#include <cstdint>

namespace odekit {

// Initialises ODE once per plugin library (dInitODE2, guarded by std::call_once; ODE counts the
// calls, so several plugins in one process are fine) and makes sure the calling thread has its
// ODE data (dAllocateODEDataForThread, once per thread). The first call installs the handlers
// below. dCloseODE is never called: a plugin cannot know whether another plugin in the process
// still uses ODE. The ODE data of a thread that ends is not released either
// (dCleanupODEAllDataForThread is not called): a small leak per thread that ever stepped a world.
// Cheap after the first call: call it at the start of every entry point that touches ODE.
void ensure_ode();

// Installs handlers that turn ODE errors and debug assertions into siglab::sdk::Error (status
// SIGLAB_E_INTERNAL) instead of ODE's default abort(), and forward ODE messages (warnings such as
// "LCP internal error") to the current log sink. ODE's handlers are process-global and the last
// plugin to install wins, so every World reinstalls them when it is built (at each reset): the
// handlers of the plugin that is running are then in place, and a plugin library that has been
// unloaded is never called back once another plugin has reset an episode.
void install_handlers();

// Where ODE messages go on this thread while a scope is alive (nullptr: stderr).
class MessageScope {
 public:
  explicit MessageScope(const siglab::sdk::Host* host);
  ~MessageScope();
  MessageScope(const MessageScope&) = delete;
  MessageScope& operator=(const MessageScope&) = delete;

 private:
  const siglab::sdk::Host* previous_;
};

// Number of ODE messages seen on this thread (tests and diagnostics).
uint64_t message_count();

// While one is alive on this thread, ODE's "LCP internal error" messages are counted by it instead
// of being logged or counted above: its owner (World::step) redoes the substep they spoilt.
class LcpFailureWatch {
 public:
  LcpFailureWatch();
  ~LcpFailureWatch();
  LcpFailureWatch(const LcpFailureWatch&) = delete;
  LcpFailureWatch& operator=(const LcpFailureWatch&) = delete;
  int failures() const { return failures_; }

 private:
  int failures_ = 0;
  int* previous_;
};

// ODE's configuration string, e.g. "ODE ODE_EXT_trimesh ... ODE_double_precision".
const char* configuration();

}  // namespace odekit
