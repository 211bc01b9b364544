// Resuming a run on the database side: marks say where its rows stood at a checkpoint; resume_run
// removes what came after (resume events excepted), puts the row back to running and records the
// resume; a finished run is refused and an unknown one named.
#include <catch2/catch.hpp>

#include "db_test_support.hpp"

using namespace siglab::db;
using siglab::db::test::TempDir;

TEST_CASE("resume_run removes the rows after the checkpoint's marks and reopens the row", "[db][resume]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("r.db"));
  RunWriter w(db, test::sample_info());
  const int64_t id = w.run_id();
  for (int t = 100; t <= 200; t += 100) {
    w.scalar(t, t, "loss", t);
    w.episode(t, t, EpisodeKind::Train, -1.0, 50, false);
    w.event(t, t, "switch", "{}");
    w.timing(t, "env", 0.5);
  }
  RowMarks marks = w.flush_marks(200);
  marks.scalars_through = 200;
  CHECK((marks.event_id > 0 && marks.episode_id > 0 && marks.timing_rowid > 0));
  // What a killed process wrote after its checkpoint: a later period and a partial one.
  w.scalar(250, 250, "loss", 1.0);
  w.scalar(300, 300, "loss", 1.0);
  w.episode(300, 300, EpisodeKind::Eval, -2.0, 50, true);
  w.event(300, 300, "switch", "{}");
  w.timing(300, "env", 0.5);
  w.finish(RunStatus::Interrupted, "interrupted by SIGTERM at timestep 300", 300);

  resume_run(db, id, marks, 200, 200, R"({"checkpoint": "x"})");
  CHECK(test::rows(db, "SELECT status, failure_reason IS NULL, finished_at IS NULL, env_steps FROM runs") ==
        std::vector<std::vector<std::string>>{{"running", "1", "1", "200"}});
  CHECK(test::integer(db, "SELECT max(timestep) FROM scalars") == 200);
  CHECK(test::integer(db, "SELECT count(*) FROM episodes") == 2);
  CHECK(test::integer(db, "SELECT count(*) FROM timings") == 2);
  CHECK(test::rows(db, "SELECT timestep, kind FROM events ORDER BY event_id") ==
        std::vector<std::vector<std::string>>{{"100", "switch"}, {"200", "switch"}, {"200", "resume"}});

  // A second resume from the same marks keeps the first resume event: each attempt stays on record.
  resume_run(db, id, marks, 200, 200, "{}");
  CHECK(test::integer(db, "SELECT count(*) FROM events WHERE kind = 'resume'") == 2);
  // The resumed row is written by a writer attached to it, and finishes as any run does.
  RunWriter again(db, id);
  again.scalar(300, 300, "loss", 3.0);
  again.finish(RunStatus::Finished, "", 300);
  CHECK(test::text(db, "SELECT status FROM runs") == "finished");
  CHECK_THROWS_WITH(resume_run(db, id, marks, 200, 200, "{}"), Catch::Contains("has finished"));
  CHECK_THROWS_WITH(RunWriter(db, id), Catch::Contains("has finished"));
  CHECK_THROWS_WITH(stored_run(db, 99), Catch::Contains("no run with run_id 99"));
}
