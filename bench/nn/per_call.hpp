// The time of one call, for the nn benchmarks. The clock is read once per batch of calls, not per
// call: reading a thread's CPU time is a system call on some VMs (1.2 us on the Zen 5 VM of
// 2026-12-22, as long as acting on one observation at 64/64), which a per-call read would count.
#pragma once

#include <ctime>
#include <functional>

namespace siglab::bench {

inline double clock_seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Mean seconds per call of f over at least min_s of `clock`, after `warm` calls (workspaces
// sized). Calls run in batches of at least 1 ms each (or single calls where one takes longer).
inline double seconds_per_call(const std::function<void()>& f, double min_s, clockid_t clock, int warm) {
  for (int i = 0; i < warm; ++i) f();
  long batch = 1;
  for (;;) {  // find the batch (these calls warm up further)
    const double t0 = clock_seconds(clock);
    for (long i = 0; i < batch; ++i) f();
    if (clock_seconds(clock) - t0 >= 1e-3) break;
    batch *= 2;
  }
  long calls = 0;
  const double t0 = clock_seconds(clock);
  double elapsed = 0;
  do {
    for (long i = 0; i < batch; ++i) f();
    calls += batch;
    elapsed = clock_seconds(clock) - t0;
  } while (elapsed < min_s);
  return elapsed / static_cast<double>(calls);
}

}  // namespace siglab::bench
