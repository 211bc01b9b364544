// Write figures for the experiment database: rows per second against rows per flush (one
// BEGIN IMMEDIATE transaction each), and bytes per scalar point on disk (dbstat and file size).
//
//   db_write_bench [DIR]      files go to DIR (default /tmp/siglab_db_bench); use a local disk
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_support.hpp"

using namespace siglab::db;
using bench::seconds_since;

namespace {

constexpr int kKeys = 20;        // scalars per log period (losses, mu_t, sigma_t, H_sig, ...)
constexpr int64_t kPeriod = 1000;  // timesteps per log period (the spec's default)

std::vector<std::string> key_names() {
  const char* base[] = {"L_S", "L_A", "L_R", "L_ssg", "mu_t", "sigma_t", "H_sig", "R_sig",
                        "imagined/made", "imagined/rejected", "imagined/buffer", "loss/critic",
                        "loss/actor", "loss/alpha", "loss/bc", "loss/cql", "q/mean", "train/return",
                        "train/length", "env_steps"};
  return {base, base + kKeys};
}

// Non-integral values: SQLite stores integral REALs as small integers, which would flatter the size.
double value(int64_t t, int k) { return std::sin(0.001 * double(t) + k) * std::exp(-1e-6 * double(t)) + 0.1; }

// One run writing `timesteps` log periods of kKeys points, flushing every `batch` rows.
double write_run(Database& db, const RunInfo& info, int64_t timesteps, int64_t batch) {
  const auto keys = key_names();
  const auto t0 = std::chrono::steady_clock::now();
  RunWriter w(db, info);
  int64_t rows = 0;
  for (int64_t i = 1; i <= timesteps; ++i) {
    const int64_t t = i * kPeriod;
    for (int k = 0; k < kKeys; ++k) {
      w.scalar(t, t, keys[k], value(t, k));
      if (++rows % batch == 0) w.flush(t);
    }
  }
  w.finish(RunStatus::Finished, "", timesteps * kPeriod);
  return seconds_since(t0);
}

struct Size {
  double points, pgsize, payload, file;
};

Size measure(const std::string& path) {
  auto db = Database::open(path);
  db.exec("PRAGMA wal_checkpoint(TRUNCATE)");  // everything into the main file before measuring
  Size s{};
  s.points = bench::query_double(db.handle(), "SELECT count(*) FROM scalar_points");
  s.pgsize = bench::query_double(db.handle(), "SELECT sum(pgsize) FROM dbstat WHERE name = 'scalar_points'");
  s.payload = bench::query_double(db.handle(), "SELECT sum(payload) FROM dbstat WHERE name = 'scalar_points'");
  s.file = double(std::filesystem::file_size(path));
  return s;
}

void print_size(const char* label, const Size& s) {
  std::printf("%-34s %9.0f points  %6.1f B/point in scalar_points pages (%4.1f B payload)  %6.1f B/point file\n",
              label, s.points, s.pgsize / s.points, s.payload / s.points, s.file / s.points);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "/tmp/siglab_db_bench";
  std::printf("SQLite %s, WAL, synchronous=NORMAL, files in %s\n\n", sqlite3_libversion(), dir.c_str());

  std::printf("write rate: one run, %d keys per log period, flush every B rows\n", kKeys);
  std::printf("%8s %10s %10s %12s %12s\n", "B", "rows", "seconds", "rows/s", "flushes/s");
  for (int64_t batch : {1, 10, 100, 1000, 10000}) {
    const int64_t rows = batch == 1 ? 20000 : batch == 10 ? 100000 : 1000000;
    const auto path = bench::fresh_file(dir, "rate.db");
    auto db = Database::open(path);
    const double s = write_run(db, bench::bench_info("sac", "lift", "sig", "adaptive", 1), rows / kKeys, batch);
    std::printf("%8lld %10lld %10.3f %12.0f %12.0f\n", (long long)batch, (long long)rows, s, rows / s,
                rows / s / double(batch));
  }

  std::printf("\nsize: 1,000,000 points, flush every 1000 rows, checkpointed\n");
  {
    const auto path = bench::fresh_file(dir, "size_one.db");
    { auto db = Database::open(path); write_run(db, bench::bench_info("sac", "lift", "sig", "adaptive", 1), 50000, 1000); }
    print_size("1 run x 20 keys x 50k periods", measure(path));
    const auto copy = bench::fresh_file(dir, "size_one_vacuum.db");
    { auto db = Database::open(path); db.exec("VACUUM INTO '" + copy + "'"); }
    print_size("  same, after VACUUM INTO", measure(copy));
  }
  {
    // 50 runs one after another into one file (a merged sweep).
    const auto path = bench::fresh_file(dir, "size_many.db");
    {
      auto db = Database::open(path);
      for (uint64_t seed = 0; seed < 50; ++seed) {
        write_run(db, bench::bench_info("sac", "lift", "sig", "adaptive", seed), 1000, 1000);
      }
    }
    print_size("50 runs x 20 keys x 1k periods", measure(path));
  }

  // Several processes, one file: the sweep-on-one-box case. BEGIN IMMEDIATE + busy_timeout
  // means writers queue for the lock instead of failing; a child exits 1 on any error.
  for (int procs : {1, 2, 4}) {
    const auto path = bench::fresh_file(dir, "procs.db");
    { auto db = Database::open(path); }  // create and migrate once, before the race
    constexpr int64_t kPeriodsEach = 10000;  // 200,000 rows per process
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<pid_t> children;
    for (int p = 0; p < procs; ++p) {
      const pid_t pid = ::fork();
      if (pid == 0) {
        try {
          auto db = Database::open(path);
          write_run(db, bench::bench_info("sac", "lift", "sig", "adaptive", uint64_t(p)), kPeriodsEach, 1000);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "%s\n", e.what());
          ::_exit(1);
        }
        ::_exit(0);
      }
      children.push_back(pid);
    }
    int failed = 0;
    for (pid_t pid : children) {
      int status = 0;
      ::waitpid(pid, &status, 0);
      failed += !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    }
    const double s = seconds_since(t0);
    const double rows = double(procs) * kPeriodsEach * kKeys;
    if (procs == 1) std::printf("\nconcurrent writers, one file, flush every 1000 rows\n");
    std::printf("%d process(es): %9.0f rows in %6.3f s = %9.0f rows/s total, %d failed\n", procs,
                rows, s, rows / s, failed);
  }
  return 0;
}
