// A sweep rerun resumes its unfinished cells from their checkpoints: a sweep killed while a SAC +
// SIG cell runs (its worker is stopped by the parent-death signal and checkpoints), then run again,
// leaves that cell's file with one run whose tables match the same sweep left alone.
#include <catch2/catch.hpp>

#include "run_tables.hpp"
#include "sqlite_rows.hpp"
#include "sweep_support.hpp"

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

using namespace siglab::test;
namespace fs = std::filesystem;

namespace {

const char* kSigSweep = R"({
  "experiment": "sweep-resume",
  "base": {
    "env": {"name": "navigation"},
    "algorithm": {"name": "sac", "config": {"hidden": [32, 32], "batch_size": 64, "tau": 0.05}},
    "generator": {"name": "sig", "config": {"hidden": [32, 32], "batch_size": 64, "eps": 3.0, "tau": 1.0,
                                             "k_consecutive": 300, "imagine_batch": 4}},
    "trainer": {"total_timesteps": 2500, "random_steps": 200, "eval_every": 500, "eval_episodes": 2,
                "log_every": 250, "checkpoint_every": 300, "schedule": {"mode": "adaptive", "f_less": 0.015625}}},
  "axes": {"seed": [11]}
})";

Result sweep_run(const std::string& sweep, const std::string& db_dir) {
  return run_siglab({"sweep", "run", sweep, "--jobs", "1", "--db-dir", db_dir});
}

}  // namespace

TEST_CASE("a killed sweep run again resumes its cell from the checkpoint: the tables of one left alone",
          "[e2e][sweep][resume]") {
  TempDir dir("sweep-resume");
  write_file(dir.file("sig.sweep.json"), kSigSweep);
  const std::string sweep = dir.file("sig.sweep.json");
  const auto t0 = std::chrono::steady_clock::now();
  const Result ref = sweep_run(sweep, dir.file("ref"));
  const double ref_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(ref.out);
  REQUIRE(ref.exit_code == 0);
  const auto keys = manifest_keys(dir.file("ref/manifest.jsonl"));
  REQUIRE(keys.size() == 1);
  const std::string reference = dir.file("ref/cells/" + keys[0] + ".db");
  const std::string cell = dir.file("cut/cells/" + keys[0] + ".db");

  // A random moment within the first 40% of the reference's length after the first checkpoint,
  // scaled to this machine's speed, so that the kill lands mid-run on a fast idle machine too.
  std::random_device rd;
  const unsigned delay_ms = rd() % std::max(1u, unsigned(400.0 * ref_s));
  INFO("sweep killed " << delay_ms << " ms after its cell's first checkpoint");
  const int sweep_pid = start_siglab({"sweep", "run", sweep, "--jobs", "1", "--db-dir", dir.file("cut")});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(cell + "-checkpoints/run-1.ckpt") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  kill(sweep_pid, SIGKILL);
  wait_exit(sweep_pid);
  // The worker learns of it from the kernel and closes its run (or had just finished).
  std::string status;
  for (int i = 0; i < 400; ++i) {
    try {
      status = query_one(cell, "SELECT status FROM runs");
    } catch (const std::exception&) {
    }
    if (status != "running") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  REQUIRE((status == "interrupted" || status == "finished"));
  if (status == "finished") WARN("the cell finished before the kill: the rerun only skips it");

  const Result again = sweep_run(sweep, dir.file("cut"));
  INFO(again.out);
  REQUIRE(again.exit_code == 0);
  CHECK(query(cell, "SELECT run_id, status FROM runs") == Rows{{"1", "finished"}});
  CHECK(query_one(cell, "SELECT count(*) FROM events WHERE kind = 'resume'") == (status == "finished" ? "0" : "1"));
  CHECK_FALSE(fs::exists(cell + "-checkpoints/run-1.ckpt"));
  require_same_tables(reference, cell);
}
