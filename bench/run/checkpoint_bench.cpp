// Checkpoint cost: size and write time of a SAC + SIG Navigation checkpoint holding 100,000 real
// and 100,000 imagined transitions, at 64/64 and 256/256 (both SAC's and SIG's networks), and
// that cost against the run's own time for 10,000 timesteps (trainer.checkpoint_every = 10000).
//
// The checkpoint is built from the same parts the trainer writes (the two buffers' save, each
// plugin's save_state, write_checkpoint with its fsync and rename); the run's time per timestep
// is a real Trainer run of the same config into a scratch database, timed after its first updates.
//
//   siglab_checkpoint_bench [timesteps timed=300] [repeats=3]
#include <siglab/db/experiment_db.hpp>
#include <siglab/plugin/registry.hpp>
#include <siglab/rl/replay_buffer.hpp>
#include <siglab/run/checkpoint.hpp>
#include <siglab/run/session.hpp>
#include <siglab/run/trainer.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

using namespace siglab;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

namespace {

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

run::RunConfig config_of(int hidden, int64_t timesteps) {
  const nlohmann::json net = {hidden, hidden};
  nlohmann::json raw = {
      {"experiment", "bench"}, {"seed", 1}, {"env", {{"name", "navigation"}}},
      {"algorithm", {{"name", "sac"}, {"config", {{"hidden", net}, {"batch_size", 256}}}}},
      {"generator", {{"name", "sig"}, {"config", {{"hidden", net}, {"batch_size", 256}}}}},
      {"trainer", {{"total_timesteps", timesteps}, {"random_steps", 0}, {"learning_starts", 256}, {"eval_every", 0},
                   {"eval_episodes", 0}, {"log_every", 100000}, {"replay_capacity", 1000000},
                   {"imagined_capacity", 100000}}}};
  return run::resolve_run_config(raw);
}

void fill(rl::ReplayBuffer& b, size_t n, sdk::Rng& rng, bool imagined) {
  std::vector<float> o(b.obs_dim()), a(b.act_dim()), no(b.obs_dim());
  for (size_t i = 0; i < n; ++i) {
    for (auto& x : o) x = float(rng.uniform());
    for (auto& x : a) x = float(rng.uniform(-1, 1));
    for (auto& x : no) x = float(rng.uniform());
    b.add(o.data(), a.data(), -1.0f, no.data(), 1.0f, false, imagined);
    if (i % 50 == 49) b.end_episode(false, imagined ? -1.0 : 0.99);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int64_t timed = argc > 1 ? std::atoll(argv[1]) : 300;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  plugin::Registry registry;
  registry.scan_directory(SIGLAB_BENCH_PLUGIN_DIR);
  const fs::path scratch = fs::temp_directory_path() / ("siglab-ckpt-bench-" + std::to_string(getpid()));
  fs::create_directories(scratch);
  std::printf("| networks | checkpoint MB | build ms | write ms (fsync, rename) | read + check ms | "
              "10,000 timesteps s | overhead at checkpoint_every 10000 |\n|---|---|---|---|---|---|---|\n");
  for (int hidden : {64, 256}) {
    run::Session session(config_of(hidden, 256 + timed), registry);
    auto parts = session.parts();
    const auto& spec = parts.env.spec();
    sdk::Rng rng(7);

    // The run's time per timestep: a real trainer, its first 256 timesteps (before learning) off the clock.
    double per_timestep = 0;
    {
      auto db = db::Database::open((scratch / ("run" + std::to_string(hidden) + ".db")).string());
      db::RunInfo info;
      info.experiment = "bench";
      db::RunWriter writer(db, info);
      int64_t at_start = -1;
      Clock::time_point t0;
      run::Trainer trainer(session.config(), parts, writer, session.metrics(), nullptr, [&](const run::Progress& p) {
        if (at_start < 0 && p.timestep >= 256) {
          at_start = p.timestep;
          t0 = Clock::now();
        }
      });
      session.attach(trainer);
      const auto s = trainer.run();
      per_timestep = since(t0) / double(s.timesteps - at_start);
      writer.finish(db::RunStatus::Finished, "", s.env_steps);
    }

    rl::ReplayBuffer real(spec.obs_dim, spec.act_dim, 1000000), imagined(spec.obs_dim, spec.act_dim, 100000);
    fill(real, 100000, rng, false);
    fill(imagined, 100000, rng, true);
    const std::string path = (scratch / ("run-" + std::to_string(hidden) + ".ckpt")).string();
    double best_build = 1e9, best_write = 1e9, best_read = 1e9;
    size_t bytes = 0;
    for (int r = 0; r < repeats; ++r) {
      auto t0 = Clock::now();
      nn::ByteWriter w;
      real.save(w);
      imagined.save(w);
      for (const plugin::Instance* i : {static_cast<const plugin::Instance*>(&parts.env), static_cast<const plugin::Instance*>(&parts.eval_env),
                                        static_cast<const plugin::Instance*>(&parts.algorithm),
                                        static_cast<const plugin::Instance*>(parts.generator)})
        w.put_array(std::span<const uint8_t>(i->save_state()));
      run::Checkpoint c;
      c.identity = run::checkpoint_identity(1, "bench", session.config(), session.plugins_json());
      c.body = w.take();
      best_build = std::min(best_build, since(t0));
      t0 = Clock::now();
      run::write_checkpoint(path, c);
      best_write = std::min(best_write, since(t0));
      t0 = Clock::now();
      const auto back = run::read_checkpoint(path);
      run::check_identity(path, back.identity, c.identity);
      best_read = std::min(best_read, since(t0));
      bytes = fs::file_size(path);
    }
    const double run_10k = per_timestep * 10000;
    const double cost = best_build + best_write;
    std::printf("| %d/%d | %.1f | %.0f | %.0f | %.0f | %.1f | %.2f%% |\n", hidden, hidden, double(bytes) / 1e6,
                best_build * 1e3, best_write * 1e3, best_read * 1e3, run_10k, 100.0 * cost / run_10k);
    std::fflush(stdout);
  }
  fs::remove_all(scratch);
  return 0;
}
