// sweep_bench [CELLS] [TIMESTEPS] [REPEATS]: runs one grid (pendulum + random, CELLS seeds of
// TIMESTEPS timesteps each, logged every 100,000 so the run is CPU work, not flushes) with
// `siglab sweep run --jobs 1` and `--jobs 2`, each into a fresh directory, REPEATS times, and
// prints wall times, the CPU seconds the workers used, cells per second and the speed-up of 2
// workers over 1. Then the same for cells of 1 timestep: the per-cell overhead (process start,
// plugin scan and hashing, database creation). Figures only; nothing is asserted.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kDir = fs::temp_directory_path() / "siglab_sweep_bench";

std::string write_sweep(int cells, int timesteps) {
  const fs::path p = kDir / (std::to_string(cells) + "x" + std::to_string(timesteps) + ".sweep.json");
  std::string seeds;
  for (int s = 1; s <= cells; ++s) {
    if (s > 1) seeds += ',';
    seeds += std::to_string(s);
  }
  std::ofstream(p) << R"({"experiment": "bench", "base": {"env": {"name": "pendulum"}, "algorithm": {"name": "random"},
  "trainer": {"total_timesteps": )" << timesteps
                   << R"(, "eval_every": 0, "eval_episodes": 2, "log_every": 100000}},
  "axes": {"seed": [)" << seeds << "]}}\n";
  return p.string();
}

double children_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  auto sec = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return sec(u.ru_utime) + sec(u.ru_stime);
}

struct Timing {
  double wall, cpu;  // seconds; cpu = user + system of the sweep and all its workers
};

// One whole `siglab sweep run` into a fresh directory.
Timing run_sweep(const std::string& sweep, int jobs) {
  const fs::path out = kDir / (std::to_string(jobs) + "-workers");
  fs::remove_all(out);
  const std::string cmd = std::string(SIGLAB_BENCH_HOST) + " sweep run " + sweep + " --quiet --jobs " +
                          std::to_string(jobs) + " --db-dir " + out.string();
  const double cpu0 = children_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system(cmd.c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = children_cpu_seconds() - cpu0;
  if (rc != 0) {
    std::fprintf(stderr, "sweep_bench: '%s' failed (%d)\n", cmd.c_str(), rc);
    std::exit(1);
  }
  return {s, cpu};
}

void measure(const char* what, int cells, int timesteps, int repeats) {
  const std::string sweep = write_sweep(cells, timesteps);
  std::printf("%s: %d cells x %d timesteps\n", what, cells, timesteps);
  std::printf("  %-6s %-16s %-16s %-8s\n", "repeat", "1 worker (cpu)", "2 workers (cpu)", "speed-up");
  double best1 = 1e30, best2 = 1e30;
  for (int r = 1; r <= repeats; ++r) {
    // Alternate the order, so a load change on the shared machine does not favour one side.
    Timing t1, t2;
    if (r % 2 == 1) {
      t1 = run_sweep(sweep, 1);
      t2 = run_sweep(sweep, 2);
    } else {
      t2 = run_sweep(sweep, 2);
      t1 = run_sweep(sweep, 1);
    }
    best1 = std::min(best1, t1.wall);
    best2 = std::min(best2, t2.wall);
    std::printf("  %-6d %6.3f s (%5.2f) %6.3f s (%5.2f) %6.2fx\n", r, t1.wall, t1.cpu, t2.wall, t2.cpu,
                t1.wall / t2.wall);
  }
  std::printf("  best:  %.3f s (%.2f cells/s) vs %.3f s (%.2f cells/s): %.2fx; %.1f ms per cell with 1 worker\n\n",
              best1, cells / best1, best2, cells / best2, best1 / best2, 1000 * best1 / cells);
}

}  // namespace

int main(int argc, char** argv) {
  const int cells = argc > 1 ? std::atoi(argv[1]) : 8;
  const int timesteps = argc > 2 ? std::atoi(argv[2]) : 4000000;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 3;
  fs::create_directories(kDir);
  measure("grid", cells, timesteps, repeats);
  measure("overhead (1-timestep cells)", 2 * cells, 1, repeats);
  fs::remove_all(kDir);
  return 0;
}
