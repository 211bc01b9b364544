// Runs that survive interruption: a run killed (SIGKILL at a random moment) or stopped (a signal)
// and resumed from its checkpoint writes exactly the scalars, episodes and events of the same run
// left alone; bad checkpoints are refused, naming the file, and leave the run as it was.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "run_tables.hpp"
#include "sqlite_rows.hpp"

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>

using namespace siglab::test;
namespace fs = std::filesystem;

namespace {

// SAC + SIG on Navigation with small networks: it switches (loose thresholds), so the resumed part
// crosses the schedule's credit counter, SIG's model and the imagined buffer.
const char* kSigRun = R"({
  "experiment": "resume", "seed": 7,
  "env": {"name": "navigation"},
  "algorithm": {"name": "sac", "config": {"hidden": [32, 32], "batch_size": 64, "tau": 0.05}},
  "generator": {"name": "sig", "config": {"hidden": [32, 32], "batch_size": 64, "eps": 3.0, "tau": 1.0,
                                           "k_consecutive": 300, "imagine_batch": 4}},
  "trainer": {"total_timesteps": 2500, "random_steps": 200, "eval_every": 500, "eval_episodes": 2,
              "log_every": 250, "checkpoint_every": 300, "schedule": {"mode": "adaptive", "f_less": 0.015625}}
})";

// GQE samples windows of n consecutive steps: the resumed buffer must keep episode boundaries.
const char* kGqeRun = R"({
  "experiment": "resume", "seed": 3,
  "env": {"name": "navigation"},
  "algorithm": {"name": "gqe", "config": {"hidden": [32, 32], "batch_size": 32, "n": 8, "use_demos": true}},
  "trainer": {"total_timesteps": 2000, "random_steps": 0, "demo_episodes": 3, "eval_every": 500,
              "eval_episodes": 2, "log_every": 250, "checkpoint_every": 300}
})";

// SAC + MBPO: the ensemble with its Adam states and scaler, the elites, the rollout length that
// grows by env-step epoch, the imagined buffer MBPO resized, and 3 updates per timestep.
const char* kMbpoRun = R"({
  "experiment": "resume", "seed": 4,
  "env": {"name": "navigation"},
  "algorithm": {"name": "sac", "config": {"hidden": [32, 32], "batch_size": 64}},
  "generator": {"name": "mbpo", "config": {"members": 3, "elites": 2, "hidden": [32, 32],
                                            "weight_decay": [0.00005, 0.0001, 0.0001], "train_every": 200,
                                            "max_epochs": 4, "rollouts_per_step": 2, "rollout_schedule": [0, 2, 1, 3],
                                            "epoch_length": 400, "updates_per_step": 3}},
  "trainer": {"total_timesteps": 2000, "random_steps": 200, "learning_starts": 200, "eval_every": 500,
              "eval_episodes": 2, "log_every": 250, "checkpoint_every": 300}
})";

bool wait_for_file(const std::string& path, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(path)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

std::string ckpt_of(const std::string& db, int run_id = 1) {
  return db + "-checkpoints/run-" + std::to_string(run_id) + ".ckpt";
}

// The run left alone, into its own file; *seconds (if given) is how long it took.
std::string reference_run(const TempDir& dir, const std::string& config, double* seconds = nullptr) {
  const std::string db = dir.file("reference.db");
  const auto t0 = std::chrono::steady_clock::now();
  const Result r = run_siglab({"run", config, "--db", db, "--quiet"});
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  CHECK_FALSE(fs::exists(ckpt_of(db)));  // a finished run keeps no checkpoint
  return db;
}

// Resumes run 1 of db to its end; its tables must then be the reference's.
void resume_and_compare(const std::string& db, const std::string& reference) {
  const Result r = run_siglab({"run", "--resume", "1", "--db", db, "--quiet"});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  require_same_tables(reference, db);
}

// Starts the run, kills it with SIGKILL at a random moment after its first checkpoint, resumes it
// (again and again if it is killed before the next), and checks its tables against the reference.
void kill_and_resume(const std::string& json, const char* tag) {
  TempDir dir(tag);
  const std::string config = write_config(dir, json);
  double reference_s = 0;
  const std::string reference = reference_run(dir, config, &reference_s);
  const std::string db = dir.file("killed.db");
  // A random moment within the first 40% of the run's length after its first checkpoint (at 15%
  // of it): scaled by how fast this machine ran the reference, so a fast idle machine does not
  // finish the run before the kill, and a loaded one still kills it mid-run.
  std::random_device rd;
  const unsigned window_ms = std::max(1u, unsigned(400.0 * reference_s));
  const unsigned delay_ms = rd() % window_ms;
  INFO("SIGKILL " << delay_ms << " ms after the first checkpoint");
  const int pid = start_siglab({"run", config, "--db", db, "--quiet"});
  REQUIRE(wait_for_file(ckpt_of(db), 120));
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  kill(pid, SIGKILL);
  const int killed = wait_exit(pid);
  REQUIRE((killed == 128 + SIGKILL || killed == 0));
  // Killed after it had recorded its end (while removing its checkpoint, say): nothing to resume.
  const bool ended = killed == 0 || query_one(db, "SELECT status FROM runs") == "finished";
  if (ended) WARN("the run finished before the kill: only a resume of a finished run is refused here");
  if (ended) {
    CHECK(run_siglab({"run", "--resume", "1", "--db", db}).exit_code == 2);
    return;
  }
  CHECK(query_one(db, "SELECT status FROM runs") == "running");
  resume_and_compare(db, reference);
  CHECK(query_one(db, "SELECT status || ' ' || count(*) FROM runs") == "finished 1");
  CHECK(query_one(db, "SELECT count(*) FROM events WHERE kind = 'resume'") == "1");
  // Where each part ran: one platform event at the start, one at the resume's timestep.
  CHECK(query_one(db, "SELECT count(*) FROM events WHERE kind = 'platform'") == "2");
  CHECK(query_one(db, "SELECT count(*) FROM events e JOIN events r ON r.kind = 'resume' AND e.kind = 'platform' "
                      "AND e.timestep = r.timestep") == "1");
  CHECK(query_one(db, "SELECT (SELECT env_steps FROM runs) = (SELECT max(env_steps) FROM scalars)") == "1");
}

}  // namespace

TEST_CASE("SAC + SIG on Navigation killed at a random moment and resumed: the same tables as left alone",
          "[e2e][resume]") {
  kill_and_resume(kSigRun, "resume_sig");
}

TEST_CASE("GQE (windows of n steps, demonstrations) killed and resumed: the same tables as left alone",
          "[e2e][resume]") {
  kill_and_resume(kGqeRun, "resume_gqe");
}

TEST_CASE("SAC + MBPO on Navigation killed at a random moment and resumed: the same tables as left alone",
          "[e2e][resume][mbpo]") {
  kill_and_resume(kMbpoRun, "resume_mbpo");
}

TEST_CASE("every stop signal checkpoints, records the run as interrupted with its name, and resumes",
          "[e2e][resume]") {
  TempDir dir("resume_signals");
  const std::string config = write_config(dir, kSigRun);
  const std::string reference = reference_run(dir, config);
  for (int sig : {SIGTERM, SIGINT, SIGHUP, SIGUSR1, SIGPIPE}) {
    const std::string name = sig == SIGTERM ? "SIGTERM" : sig == SIGINT ? "SIGINT" : sig == SIGHUP ? "SIGHUP"
                           : sig == SIGUSR1 ? "SIGUSR1" : "SIGPIPE";
    INFO(name);
    const std::string db = dir.file(name + ".db");
    const int pid = start_siglab({"run", config, "--db", db, "--quiet"});
    REQUIRE(wait_for_file(ckpt_of(db), 120));
    kill(pid, sig);
    REQUIRE(wait_exit(pid) == 130);
    CHECK(query_one(db, "SELECT status FROM runs") == "interrupted");
    CHECK_THAT(query_one(db, "SELECT failure_reason FROM runs"), Catch::StartsWith("interrupted by " + name + " at timestep "));
    // The stop wrote its own checkpoint, at the timestep where the run stopped.
    const std::string reason = query_one(db, "SELECT failure_reason FROM runs");
    const std::string at = reason.substr(reason.rfind(' ') + 1);
    CHECK(read_file(ckpt_of(db)).find("\"timestep\":" + at + "}") != std::string::npos);
    resume_and_compare(db, reference);
  }
}

TEST_CASE("a stop during a long evaluation round ends it at once, and the resumed run plays the round again",
          "[e2e][resume]") {
  // Rounds of 50,000 Pendulum episodes (10 million steps, about a second here): long enough to be
  // stopped inside.
  const char* json = R"({
    "experiment": "resume", "seed": 4, "env": {"name": "pendulum"}, "algorithm": {"name": "random"},
    "trainer": {"total_timesteps": 1500, "eval_every": 1000, "eval_episodes": 50000, "log_every": 250}})";
  TempDir dir("resume_eval");
  const std::string config = write_config(dir, json);
  const std::string reference = reference_run(dir, config);
  const std::string db = dir.file("stopped.db");
  const int pid = start_siglab({"run", config, "--db", db, "--quiet"});
  // The scalars of t = 1000 come after its round: once those of 750 are in, the round is near.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    try {
      if (query_one(db, "SELECT count(*) FROM scalars WHERE timestep = 750") != "0") break;
    } catch (const std::exception&) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGINT);
  REQUIRE(wait_exit(pid) == 130);
  // Stopped inside the round at 1000: a stop seen only between rounds would have let it finish.
  CHECK(query_one(db, "SELECT failure_reason FROM runs") == "interrupted by SIGINT at timestep 1000");
  CHECK(query_one(db, "SELECT count(*) FROM episodes WHERE kind = 'eval'") == "0");
  resume_and_compare(db, reference);
}

TEST_CASE("a truncated, a corrupt or a foreign checkpoint is refused naming the file, and the run stays as it was",
          "[e2e][resume]") {
  TempDir dir("resume_bad");
  const std::string config = write_config(dir, kSigRun);
  const std::string db = dir.file("bad.db");
  const int pid = start_siglab({"run", config, "--db", db, "--quiet"});
  REQUIRE(wait_for_file(ckpt_of(db), 120));
  kill(pid, SIGTERM);
  REQUIRE(wait_exit(pid) == 130);
  const std::string ckpt = ckpt_of(db);
  const std::string good = read_file(ckpt);
  auto row = [&] {
    return query(db, "SELECT status, failure_reason, env_steps, (SELECT count(*) FROM scalar_points WHERE run_id = 1), "
                     "(SELECT count(*) FROM events WHERE run_id = 1), (SELECT count(*) FROM episodes WHERE run_id = 1) "
                     "FROM runs WHERE run_id = 1");
  };
  const Rows before = row();

  SECTION("truncated") {
    write_file(ckpt, good.substr(0, good.size() / 2));
    const Result r = run_siglab({"run", "--resume", "1", "--db", db});
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.out, Catch::Contains(ckpt + ": truncated checkpoint"));
  }
  SECTION("corrupt") {
    std::string bad = good;
    bad[bad.size() / 2] = char(bad[bad.size() / 2] ^ 0x5a);
    write_file(ckpt, bad);
    const Result r = run_siglab({"run", "--resume", "1", "--db", db});
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.out, Catch::Contains(ckpt + ": corrupt checkpoint"));
  }
  SECTION("missing") {
    fs::remove(ckpt);
    const Result r = run_siglab({"run", "--resume", "1", "--db", db});
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.out, Catch::Contains(ckpt + ": no checkpoint"));
  }
  SECTION("of another config") {
    // The stored config edited behind the run's back: the checkpoint no longer belongs to it.
    sqlite_exec(db, "UPDATE runs SET config_json = json_set(config_json, '$.trainer.eval_episodes', 3)");
    const Result r = run_siglab({"run", "--resume", "1", "--db", db});
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.out, Catch::Contains(ckpt + ": checkpoint of another run, build, plugin or config"));
    CHECK_THAT(r.out, Catch::Contains("resolved config (sha256): the checkpoint has "));
    sqlite_exec(db, "UPDATE runs SET config_json = json_set(config_json, '$.trainer.eval_episodes', 2)");
  }
  SECTION("of another run") {
    // Run 2 (another seed) stopped with its own checkpoint, which is then replaced by run 1's.
    const int second = start_siglab({"run", config, "--db", db, "--quiet", "--seed", "8"});
    REQUIRE(wait_for_file(ckpt_of(db, 2), 120));
    kill(second, SIGTERM);
    REQUIRE(wait_exit(second) == 130);
    fs::copy_file(ckpt, ckpt_of(db, 2), fs::copy_options::overwrite_existing);
    const Result r = run_siglab({"run", "--resume", "2", "--db", db});
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.out, Catch::Contains(ckpt_of(db, 2) + ": checkpoint of another run, build, plugin or config (run_id: "
                                      "the checkpoint has 1, this run 2; resolved config (sha256)"));
    CHECK(query_one(db, "SELECT status FROM runs WHERE run_id = 2") == "interrupted");
  }
  CHECK(row() == before);
  CHECK(query_one(db, "SELECT count(*) FROM events WHERE kind = 'resume'") == "0");
  // The good file back: the run resumes as if nothing had happened.
  write_file(ckpt, good);
  CHECK(run_siglab({"run", "--resume", "1", "--db", db, "--quiet"}).exit_code == 0);
}

TEST_CASE("a finished run is not resumed", "[e2e][resume]") {
  TempDir dir("resume_finished");
  const std::string db = dir.file("f.db");
  REQUIRE(run_siglab({"run", write_config(dir, kShortRun), "--db", db, "--quiet"}).exit_code == 0);
  const Result r = run_siglab({"run", "--resume", "1", "--db", db});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("run 1 has finished; there is nothing to resume"));
  CHECK(run_siglab({"run", "--resume", "9", "--db", db}).exit_code == 2);
}

TEST_CASE("a sweep cell whose checkpoint this build cannot load starts a new attempt instead of failing for good",
          "[e2e][resume]") {
  TempDir dir("cell-stale-ckpt");
  write_file(dir.file("base.json"), kShortRun);
  write_file(dir.file("sweep.json"), R"({"base": "base.json", "axes": {"seed": [6]}})");
  REQUIRE(run_siglab({"sweep", "expand", dir.file("sweep.json"), "--out", dir.file("cells.jsonl")}).exit_code == 0);
  const std::string db = dir.file("cell.db");
  REQUIRE(run_siglab({"run", "--manifest", dir.file("cells.jsonl"), "--index", "0", "--db", db, "--quiet"}).exit_code == 0);
  // As a session that ended mid-cell and a rebuild leave it: the attempt unfinished, its
  // checkpoint one this build does not take.
  REQUIRE(shell("sqlite3 " + db + " \"UPDATE runs SET status = 'interrupted', finished_at = NULL\"").exit_code == 0);
  fs::create_directories(fs::path(ckpt_of(db)).parent_path());
  write_file(ckpt_of(db), "a checkpoint written by another build");
  const Result again = run_siglab({"run", "--manifest", dir.file("cells.jsonl"), "--index", "0", "--db", db, "--quiet"});
  INFO(again.out);
  CHECK(again.exit_code == 0);
  CHECK_THAT(again.out, Catch::Contains("not resuming run 1") && Catch::Contains("starting a new attempt"));
  CHECK(query(db, "SELECT run_id, status FROM runs ORDER BY run_id") == Rows{{"1", "interrupted"}, {"2", "finished"}});
  // An explicit --resume is never redirected: it is refused, the run left as it was.
  write_file(ckpt_of(db), "a checkpoint written by another build");
  const Result refused = run_siglab({"run", "--resume", "1", "--db", db, "--quiet"});
  CHECK(refused.exit_code == 2);
  CHECK(query_one(db, "SELECT status FROM runs WHERE run_id = 1") == "interrupted");
}
