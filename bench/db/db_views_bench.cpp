// How long the paper's views take over a paper-sized sweep: 5 algorithms x 5 envs x 4 schedules
// x 5 seeds = 500 runs, 50 eval rounds of 10 episodes each (250,000 eval episodes). Also the
// correlated-subquery form of steps-to-threshold, to show why the views are JOIN + GROUP BY.
//
//   db_views_bench [DIR]      files go to DIR (default /tmp/siglab_db_bench)
#include <cstdio>
#include <random>
#include <string>

#include "bench_support.hpp"

using namespace siglab::db;
using bench::seconds_since;

namespace {

constexpr int kRounds = 50, kEpisodes = 10;
constexpr int64_t kEvalEvery = 5000;

struct Schedule {
  const char* generator;
  const char* switch_mode;
};

void build_sweep(Database& db) {
  const char* algorithms[] = {"sac", "td3", "gqe", "oefd", "cql"};
  const char* envs[] = {"lift", "door", "extraction", "push", "navigation"};
  const Schedule schedules[] = {{"none", "never"}, {"sig", "adaptive"}, {"sig", "fixed"}, {"none", "fixed"}};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  for (const char* a : algorithms)
    for (const char* e : envs)
      for (const auto& s : schedules)
        for (uint64_t seed = 0; seed < 5; ++seed) {
          RunWriter w(db, bench::bench_info(a, e, s.generator, s.switch_mode, seed));
          const bool reduces = std::string(s.switch_mode) != "never";
          const int64_t switch_t = reduces ? kEvalEvery * (10 + int64_t(u(rng) * 20)) : 0;
          int64_t env_steps = 0;
          for (int r = 1; r <= kRounds; ++r) {
            const int64_t t = kEvalEvery * r;
            env_steps = (!reduces || t <= switch_t) ? t : switch_t + (t - switch_t) / 250;
            // success probability rises with training, faster for some runs
            const double p = std::min(1.0, double(r) / (20 + 30 * u(rng)));
            for (int k = 0; k < kEpisodes; ++k) {
              const bool ok = u(rng) < p;
              w.episode(t, env_steps, EpisodeKind::Eval, ok ? -10 * u(rng) : -50, ok ? 20 : 50, ok);
            }
            if (reduces && t == switch_t) w.event(t, env_steps, "switch", "{}");
            w.flush(env_steps);
          }
          w.finish(RunStatus::Finished, "", env_steps);
        }
}

void time_query(sqlite3* db, const char* label, const std::string& sql) {
  bench::drain(db, sql);  // warm the page cache, as a user's second query would be
  const auto t0 = std::chrono::steady_clock::now();
  const long n = bench::drain(db, sql);
  std::printf("%-44s %7ld rows %10.4f s\n", label, n, seconds_since(t0));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "/tmp/siglab_db_bench";
  const auto path = bench::fresh_file(dir, "views.db");
  auto db = Database::open(path);
  const auto t0 = std::chrono::steady_clock::now();
  build_sweep(db);
  std::printf("SQLite %s; sweep of 500 runs x %d eval rounds x %d episodes written in %.2f s\n\n",
              sqlite3_libversion(), kRounds, kEpisodes, seconds_since(t0));
  sqlite3* h = db.handle();
  time_query(h, "SELECT * FROM v_eval", "SELECT * FROM v_eval");
  time_query(h, "v_eval WHERE run_id = 250 (one curve)", "SELECT * FROM v_eval WHERE run_id = 250");
  time_query(h, "SELECT * FROM v_env_steps", "SELECT * FROM v_env_steps");
  time_query(h, "SELECT * FROM v_steps_to_threshold", "SELECT * FROM v_steps_to_threshold");
  time_query(h, "SELECT * FROM v_reduction_ratio", "SELECT * FROM v_reduction_ratio");
  time_query(h, "SELECT * FROM v_switch_ablation", "SELECT * FROM v_switch_ablation");
  time_query(h, "SELECT * FROM v_curve", "SELECT * FROM v_curve");
  time_query(h, "SELECT * FROM run_status", "SELECT * FROM run_status");
  // The form the views avoid: one evaluation of v_eval per run.
  time_query(h, "correlated subquery over v_eval (500 runs)",
             "SELECT r.run_id, (SELECT MIN(e.timestep) FROM v_eval e WHERE e.run_id = r.run_id "
             "AND e.success_rate >= 0.8) FROM runs r");
  return 0;
}
