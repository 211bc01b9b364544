// The parts of the local runner that need no worker: paths, the progress line, and where a cell
// stands in its file. The workers themselves are tested end to end (tests/e2e/sweep).
#include <catch2/catch.hpp>

#include "../db/db_test_support.hpp"

#include <siglab/db/run_keys.hpp>
#include <siglab/sweep/local_runner.hpp>

using namespace siglab::sweep;

TEST_CASE("progress line: counts, elapsed time and ETA", "[sweep]") {
  Progress p;
  p.total = 40;
  p.skipped = 3;
  p.finished = 8;
  p.failed = 1;
  p.running = 2;
  p.elapsed_s = 41;
  p.eta_s = 130;
  CHECK(progress_line(p) == "sweep 12/40 | 3 skipped, 8 done, 1 failed, 2 running | 0:41 elapsed | ETA 2:10");
  p.skipped = 0;
  p.eta_s = -1;
  p.elapsed_s = 3725;
  CHECK(progress_line(p) == "sweep 9/40 | 8 done, 1 failed, 2 running | 1:02:05 elapsed | ETA --");
}

TEST_CASE("a cell's files are named by its key", "[sweep]") {
  CHECK(cell_db_path("/d", "abc") == "/d/cells/abc.db");
  CHECK(cell_log_path("/d", "abc") == "/d/logs/abc.log");
  CHECK_FALSE(cell_finished("/nonexistent/x.db", "abc"));
}

TEST_CASE("a cell's state: failed in its own run, or stopped from outside", "[sweep]") {
  using siglab::db::RunStatus;
  siglab::db::test::TempDir tmp;
  const std::string path = tmp.file("cell.db");
  CHECK(cell_state(path, "k") == CellState::NotRun);
  auto db = siglab::db::Database::open(path);
  auto info = siglab::db::test::sample_info();
  info.run_key = "k";
  // Each attempt replaces the last as the cell's newest one.
  auto attempt = [&](RunStatus status, const std::string& reason) {
    siglab::db::RunWriter w(db, info);
    w.finish(status, reason, 10);
  };
  CHECK(cell_state(path, "k") == CellState::NotRun);  // the file exists, the key has no run
  attempt(RunStatus::Failed, "algorithm 'sac': update: actor loss diverged (NaN/Inf)");
  CHECK(cell_state(path, "k") == CellState::FailedInRun);
  attempt(RunStatus::Interrupted, "interrupted by SIGTERM");
  CHECK(cell_state(path, "k") == CellState::Stopped);
  attempt(RunStatus::Failed, "worker killed by signal 9 (Killed)");
  CHECK(cell_state(path, "k") == CellState::Stopped);
  {
    siglab::db::RunWriter dead(db, info);  // stays 'running' while alive, as after SIGKILL
    dead.flush(0);
    CHECK(cell_state(path, "k") == CellState::Stopped);
    CHECK(siglab::db::fail_running_runs(db, "k", "abandoned: its sweep stopped before the run ended") == 1);
    CHECK(cell_state(path, "k") == CellState::Stopped);
  }
  attempt(RunStatus::Failed, "env 'door': step: action holds NaN or Inf");
  CHECK(cell_state(path, "k") == CellState::FailedInRun);
  attempt(RunStatus::Finished, "");
  CHECK(cell_state(path, "k") == CellState::Finished);
  CHECK(cell_finished(path, "k"));
  CHECK(cell_state(path, "other") == CellState::NotRun);
}
