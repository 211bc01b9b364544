// The parts of the local runner that need no worker: paths and the progress line. The workers
// themselves are tested end to end (tests/e2e/sweep).
#include <catch2/catch.hpp>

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
