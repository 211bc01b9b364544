#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace siglab::cli {

std::string progress_line(const run::Progress& p) {
  char buf[256];
  const double rate = p.seconds > 0 ? p.timestep / p.seconds : 0.0;
  const double eta = rate > 0 ? (p.total_timesteps - p.timestep) / rate : 0.0;
  char eval[64] = "eval -";
  if (p.eval_return) std::snprintf(eval, sizeof eval, "eval %.1f success %.2f", *p.eval_return, p.eval_success.value_or(0.0));
  std::snprintf(buf, sizeof buf, "t %lld/%lld %3.0f%% | env steps %lld | %s | %.0f t/s | ETA %d:%02d",
                (long long)p.timestep, (long long)p.total_timesteps,
                p.total_timesteps ? 100.0 * p.timestep / p.total_timesteps : 0.0, (long long)p.env_steps, eval, rate,
                int(eta) / 60, int(eta) % 60);
  return buf;
}

ProgressPrinter::ProgressPrinter() : tty_(isatty(STDERR_FILENO) != 0) {}

void ProgressPrinter::update(const run::Progress& p) {
  if (!tty_ || (p.seconds - last_ < 0.25 && p.timestep != p.total_timesteps)) return;
  last_ = p.seconds;
  std::fprintf(stderr, "\r\033[K%s", progress_line(p).c_str());
  std::fflush(stderr);
  printed_ = true;
}

void ProgressPrinter::finish() {
  if (printed_) std::fprintf(stderr, "\n");
  printed_ = false;
}

}  // namespace siglab::cli
