// How a run ends: killed (SIGKILL), stopped (SIGTERM/SIGINT) or failed, and what the database
// says afterwards. A dead run must leave a database that opens, passes integrity_check, keeps
// every committed row and does not claim the run finished.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "sqlite_rows.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

using namespace siglab::test;

namespace {

const char* kLongRun = R"({
  "experiment": "lifecycle", "seed": 5,
  "env": {"name": "pendulum"}, "algorithm": {"name": "random"},
  "trainer": {"total_timesteps": 100000000, "eval_every": 20000, "eval_episodes": 1, "log_every": 500}
})";

// Waits until the run has committed at least `rows` scalar rows (or gives up after 60 s).
void wait_for_rows(const std::string& db, int rows) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    try {
      if (std::filesystem::exists(db) && std::stoi(query_one(db, "SELECT count(*) FROM scalar_points")) >= rows) return;
    } catch (const std::exception&) {
      // the schema may not be there yet
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  FAIL("the run wrote no rows within 60 s");
}

}  // namespace

TEST_CASE("SIGKILL mid-run: the database opens, passes integrity_check, keeps its rows, run not finished",
          "[e2e][kill]") {
  TempDir dir("sigkill");
  const std::string db = dir.file("k.db");
  const pid_t pid = start_siglab({"run", write_config(dir, kLongRun), "--db", db});
  wait_for_rows(db, 40);
  kill(pid, SIGKILL);
  CHECK(wait_exit(pid) == 128 + SIGKILL);
  CHECK(query_one(db, "PRAGMA integrity_check") == "ok");
  CHECK(query_one(db, "SELECT status FROM runs") == "running");
  CHECK(query_one(db, "SELECT finished_at IS NULL FROM runs") == "1");
  CHECK(std::stoi(query_one(db, "SELECT count(*) FROM scalar_points")) >= 40);
  // The heartbeat is the last commit; once it is old enough the run shows as stale.
  CHECK(query_one(db, "SELECT heartbeat_at > 0 FROM runs") == "1");
  // Every committed log period is complete: rows come in whole periods (one commit each).
  CHECK(query_one(db, "SELECT count(DISTINCT n) FROM (SELECT timestep, count(*) AS n FROM scalar_points GROUP BY timestep)") == "1");
}

TEST_CASE("SIGTERM and SIGINT stop the run cleanly, marked interrupted", "[e2e][kill]") {
  for (int sig : {SIGTERM, SIGINT}) {
    TempDir dir("sigterm");
    const std::string db = dir.file("t.db");
    const pid_t pid = start_siglab({"run", write_config(dir, kLongRun), "--db", db});
    wait_for_rows(db, 10);
    kill(pid, sig);
    CHECK(wait_exit(pid) == 130);
    CHECK(query_one(db, "PRAGMA integrity_check") == "ok");
    CHECK(query_one(db, "SELECT status FROM runs") == "interrupted");
    CHECK_THAT(query_one(db, "SELECT failure_reason FROM runs"),
               Catch::StartsWith(sig == SIGTERM ? "interrupted by SIGTERM at timestep " : "interrupted by SIGINT at timestep "));
    CHECK(query_one(db, "SELECT finished_at IS NOT NULL FROM runs") == "1");
  }
}

TEST_CASE("an algorithm that fails mid-run: status failed with its message, earlier rows kept", "[e2e]") {
  TempDir dir("failed");
  const std::string db = dir.file("f.db");
  const Result r = run_siglab({"run", write_config(dir, R"({
      "env": {"name": "pendulum"}, "algorithm": {"name": "failing", "config": {"fail_at": 1500}},
      "trainer": {"total_timesteps": 5000, "log_every": 500, "eval_every": 1000, "eval_episodes": 1}})"),
                           "--db", db, "--plugin-dir", std::string(SIGLAB_TEST_FIXTURE_DIR) + "/failing"});
  INFO(r.out);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains("loss diverged (fixture) at t=1500"));
  CHECK(query_one(db, "SELECT status FROM runs") == "failed");
  CHECK_THAT(query_one(db, "SELECT failure_reason FROM runs"),
             Catch::Contains("algorithm 'failing': update: loss diverged (fixture) at t=1500"));
  CHECK(query_one(db, "SELECT max(timestep) FROM scalars WHERE key = 'loss/fixture'") == "1500");
  CHECK(query_one(db, "SELECT count(*) FROM episodes WHERE kind = 'eval'") == "1");
  // An event the plugin reported through the host lands at the timestep it happened.
  CHECK(query_one(db, "SELECT timestep || ':' || json_extract(payload, '$.timestep') FROM events WHERE kind = 'fixture_first_update'") ==
        "4:4");  // batch size 4: the first update is at t = 4
}
