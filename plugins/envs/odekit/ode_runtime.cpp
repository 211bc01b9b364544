#include "odekit/ode_runtime.hpp"

#include <ode/ode.h>

#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <string>

namespace odekit {
namespace {

thread_local const siglab::sdk::Host* t_sink = nullptr;
thread_local uint64_t t_messages = 0;
thread_local bool t_thread_ready = false;
thread_local int* t_lcp_failures = nullptr;  // the active LcpFailureWatch's counter

std::string format(int errnum, const char* msg, va_list ap) {
  char text[512];
  std::vsnprintf(text, sizeof text, msg ? msg : "(no message)", ap);
  return "ODE " + std::to_string(errnum) + ": " + text;
}

// ODE says error and debug handlers must not return. Throwing unwinds through libode's C++
// frames back to the SDK's guard at the C boundary; the world that was stepping is then marked
// broken (World::step) and the episode has to be reset.
[[noreturn]] void on_error(int errnum, const char* msg, va_list ap) {
  throw siglab::sdk::Error(SIGLAB_E_INTERNAL, format(errnum, msg, ap) + " (ODE error)");
}
[[noreturn]] void on_debug(int errnum, const char* msg, va_list ap) {
  throw siglab::sdk::Error(SIGLAB_E_INTERNAL, format(errnum, msg, ap) + " (ODE assertion)");
}
void on_message(int errnum, const char* msg, va_list ap) {
  if (errnum == d_ERR_LCP && t_lcp_failures) {
    ++*t_lcp_failures;
    return;
  }
  ++t_messages;
  const std::string text = format(errnum, msg, ap);
  if (t_sink) t_sink->log(SIGLAB_LOG_WARNING, text);
  else std::fprintf(stderr, "%s\n", text.c_str());
}

}  // namespace

void install_handlers() {
  dSetErrorHandler(&on_error);
  dSetDebugHandler(&on_debug);
  dSetMessageHandler(&on_message);
}

void ensure_ode() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!dInitODE2(0)) throw siglab::sdk::Error(SIGLAB_E_INTERNAL, "dInitODE2 failed");
    install_handlers();
  });
  if (!t_thread_ready) {
    if (!dAllocateODEDataForThread(dAllocateMaskAll))
      throw siglab::sdk::Error(SIGLAB_E_INTERNAL, "dAllocateODEDataForThread failed");
    t_thread_ready = true;
  }
}

MessageScope::MessageScope(const siglab::sdk::Host* host) : previous_(t_sink) { t_sink = host; }
MessageScope::~MessageScope() { t_sink = previous_; }

uint64_t message_count() { return t_messages; }

LcpFailureWatch::LcpFailureWatch() : previous_(t_lcp_failures) { t_lcp_failures = &failures_; }
LcpFailureWatch::~LcpFailureWatch() { t_lcp_failures = previous_; }

const char* configuration() {
  ensure_ode();
  return dGetConfiguration();
}

}  // namespace odekit
