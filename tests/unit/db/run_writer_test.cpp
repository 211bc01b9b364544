// RunWriter: what goes in comes back out through the public views, with NaN as NULL and the run
// lifecycle (running -> finished | failed | interrupted) in the runs row.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "db_test_support.hpp"

using namespace siglab::db;
using siglab::db::test::TempDir;

TEST_CASE("a run row carries its identity and provenance", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("r.db"));
  auto info = test::sample_info();
  info.generator = "sig";
  info.switch_mode = "adaptive";
  RunWriter w(db, info);
  const auto id = std::to_string(w.run_id());
  auto row = test::rows(db, "SELECT x.name, r.algorithm, r.env, r.generator, r.seed, r.switch_mode, "
                            "r.status, r.host, r.git_revision, r.host_version, r.command_line, "
                            "r.total_timesteps, json_extract(r.config_json, '$.seed'), "
                            "json_extract(r.plugins, '$[0].name'), length(r.run_uuid), "
                            "r.heartbeat_at >= r.started_at, r.finished_at IS NULL "
                            "FROM runs r JOIN experiments x USING (experiment_id) WHERE run_id = " + id);
  REQUIRE(row.size() == 1);
  CHECK(row[0] == std::vector<std::string>{"exp", "sac", "lift", "sig", "7", "adaptive", "running",
                                           "testhost", "abc123", "0.1.0", "siglab run quickstart",
                                           "1000", "7", "sac", "36", "1", "1"});
  // The experiment row is shared by later runs of the same experiment; uuids differ.
  RunWriter w2(db, info);
  CHECK(test::integer(db, "SELECT count(*) FROM experiments") == 1);
  CHECK(test::integer(db, "SELECT count(DISTINCT run_uuid) FROM runs") == 2);
  CHECK(test::text(db, "SELECT run_uuid FROM runs WHERE run_id = " + id).substr(14, 1) == "4");
}

TEST_CASE("bad run info is refused before anything is written", "[db]") {
  TempDir tmp;
  const auto path = tmp.file("bad.db");
  auto db = Database::open(path);
  auto info = test::sample_info();
  info.switch_mode = "sometimes";
  CHECK_THROWS_WITH(RunWriter(db, info), Catch::StartsWith(path + ": switch_mode"));
  info = test::sample_info();
  info.config_json = "{not json";
  CHECK_THROWS_WITH(RunWriter(db, info), Catch::Contains("config_json"));
  info = test::sample_info();
  info.experiment.clear();
  CHECK_THROWS_AS(RunWriter(db, info), DbError);
  CHECK(test::integer(db, "SELECT count(*) FROM runs") == 0);
}

TEST_CASE("scalars, events, episodes and timings round-trip through the public names", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("rt.db"));
  int64_t run = 0;
  {
    RunWriter w(db, test::sample_info());
    run = w.run_id();
    w.scalar(1000, 1000, "loss/critic", 0.5);
    w.scalar(1000, 1000, "L_ssg", 1.25);
    w.scalar(2000, 1500, "loss/critic", 0.25);
    w.scalar(2000, 1500, "L_ssg", std::numeric_limits<double>::quiet_NaN());
    w.scalar(2000, 1500, "L_ssg", std::numeric_limits<double>::infinity());  // re-logged: last wins
    w.event(1500, 1200, "switch", R"({"mu":0.1,"sigma":0.05})");
    w.event(1, 1, "l0", "");
    w.episode(1000, 1000, EpisodeKind::Train, -12.5, 50, false);
    w.episode(1000, 1000, EpisodeKind::Eval, std::nan(""), 20, true);
    w.episode(0, 0, EpisodeKind::Demo, 0.0, 17, true);
    w.timing(1000, "env", 0.75);
    // Nothing is visible before the flush: rows are buffered.
    CHECK(test::integer(db, "SELECT count(*) FROM scalars") == 0);
    w.flush(1500);
    CHECK(test::integer(db, "SELECT env_steps FROM runs WHERE run_id = " + std::to_string(run)) == 1500);
    w.finish(RunStatus::Finished, "", 1500);
  }
  const auto r = " WHERE run_id = " + std::to_string(run);
  CHECK(test::rows(db, "SELECT timestep, env_steps, key, value FROM scalars" + r +
                           " ORDER BY key, timestep") ==
        std::vector<std::vector<std::string>>{{"1000", "1000", "L_ssg", "1.25"},
                                              {"2000", "1500", "L_ssg", "Inf"},
                                              {"1000", "1000", "loss/critic", "0.5"},
                                              {"2000", "1500", "loss/critic", "0.25"}});
  CHECK(test::rows(db, "SELECT timestep, env_steps, kind, json_extract(payload, '$.sigma'), "
                       "payload IS NULL FROM events" + r + " ORDER BY timestep") ==
        std::vector<std::vector<std::string>>{{"1", "1", "l0", "NULL", "1"},
                                              {"1500", "1200", "switch", "0.05", "0"}});
  // `return` needs no quoting (not an SQLite keyword in 3.40).
  CHECK(test::rows(db, "SELECT timestep, env_steps, kind, return, length, success FROM episodes" + r +
                       " ORDER BY kind") ==
        std::vector<std::vector<std::string>>{{"0", "0", "demo", "0.0", "17", "1"},
                                              {"1000", "1000", "eval", "NULL", "20", "1"},
                                              {"1000", "1000", "train", "-12.5", "50", "0"}});
  CHECK(test::rows(db, "SELECT timestep, phase, seconds FROM timings" + r) ==
        std::vector<std::vector<std::string>>{{"1000", "env", "0.75"}});
  CHECK(test::integer(db, "SELECT count(*) FROM metric_keys") == 2);
}

TEST_CASE("NaN is stored as NULL", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("nan.db"));
  RunWriter w(db, test::sample_info());
  w.scalar(1, 1, "loss/actor", std::numeric_limits<double>::quiet_NaN());
  w.scalar(2, 2, "loss/actor", -std::numeric_limits<double>::quiet_NaN());
  w.timing(1, "policy", std::nan(""));
  w.flush(2);
  CHECK(test::integer(db, "SELECT count(*) FROM scalars WHERE value IS NULL") == 2);
  CHECK(test::text(db, "SELECT typeof(value) FROM scalar_points LIMIT 1") == "null");
  CHECK(test::text(db, "SELECT seconds IS NULL FROM timings") == "1");
}

TEST_CASE("finish records the final status, reason and time", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("fin.db"));
  struct Case {
    RunStatus status;
    const char* reason;
    const char* want_status;
    const char* want_reason;
  };
  for (const Case& c : {Case{RunStatus::Finished, "ignored", "finished", "NULL"},
                        Case{RunStatus::Failed, "loss became NaN at t=1234", "failed",
                             "loss became NaN at t=1234"},
                        Case{RunStatus::Interrupted, "SIGINT", "interrupted", "SIGINT"}}) {
    RunWriter w(db, test::sample_info());
    w.scalar(10, 10, "x", 1.0);  // buffered rows commit with the status
    w.finish(c.status, c.reason, 99);
    auto row = test::rows(db, "SELECT status, failure_reason, finished_at >= started_at, env_steps, "
                              "(SELECT count(*) FROM scalars s WHERE s.run_id = r.run_id) "
                              "FROM runs r WHERE run_id = " + std::to_string(w.run_id()));
    CHECK(row[0] == std::vector<std::string>{c.want_status, c.want_reason, "1", "99", "1"});
    CHECK_THROWS_AS(w.scalar(11, 11, "x", 1.0), DbError);
    CHECK_THROWS_AS(w.finish(RunStatus::Finished, "", 99), DbError);
  }
  RunWriter w(db, test::sample_info());
  CHECK_THROWS_AS(w.finish(RunStatus::Running, "", 0), DbError);
}

TEST_CASE("a writer destroyed without finish flushes and marks the run failed", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("d.db"));
  int64_t run = 0;
  try {
    RunWriter w(db, test::sample_info());
    run = w.run_id();
    w.scalar(5, 5, "loss/critic", 3.0);
    throw std::runtime_error("trainer blew up");
  } catch (const std::runtime_error&) {
  }
  const auto r = std::to_string(run);
  CHECK(test::integer(db, "SELECT count(*) FROM scalars WHERE run_id = " + r) == 1);
  CHECK(test::text(db, "SELECT status FROM runs WHERE run_id = " + r) == "failed");
  CHECK_THAT(test::text(db, "SELECT failure_reason FROM runs WHERE run_id = " + r),
             Catch::Contains("unwinding"));
}

TEST_CASE("an invalid event payload is refused at once and does not poison the batch", "[db]") {
  TempDir tmp;
  const auto path = tmp.file("ev.db");
  auto db = Database::open(path);
  RunWriter w(db, test::sample_info());
  w.scalar(1, 1, "a", 1.0);
  CHECK_THROWS_WITH(w.event(1, 1, "switch", "{oops"), Catch::StartsWith(path + ": event 'switch'"));
  w.flush(1);
  CHECK(test::integer(db, "SELECT count(*) FROM scalars") == 1);
  CHECK(test::integer(db, "SELECT count(*) FROM events") == 0);
}

TEST_CASE("a flush that cannot get the write lock keeps its rows for the next flush", "[db]") {
  TempDir tmp;
  const auto path = tmp.file("busy.db");
  auto db = Database::open(path);
  RunWriter w(db, test::sample_info());
  w.scalar(1, 1, "a", 1.0);
  {
    auto other = Database::open(path);
    other.exec("PRAGMA busy_timeout = 0");
    sqlite3_busy_timeout(db.handle(), 50);  // do not wait the default 10 s in a test
    other.exec("BEGIN IMMEDIATE");
    // Locked: no failure, the rows wait in memory.
    CHECK_NOTHROW(w.flush(1));
    w.scalar(2, 2, "a", 2.0);
    CHECK_NOTHROW(w.flush(2));
    other.exec("ROLLBACK");
  }
  w.flush(2);
  CHECK(test::integer(db, "SELECT count(*) FROM scalars") == 2);
  CHECK(test::integer(db, "SELECT env_steps FROM runs") == 2);
  // Keys are shared by name across runs of one file.
  RunWriter w2(db, test::sample_info());
  w2.scalar(1, 1, "a", 2.0);
  w2.scalar(1, 1, "b", 2.0);
  w2.flush(1);
  CHECK(test::integer(db, "SELECT count(*) FROM metric_keys") == 2);
  CHECK(test::integer(db, "SELECT count(*) FROM scalars WHERE key = 'a'") == 3);
}

TEST_CASE("a write lock held past the limit fails the flush, naming the lock", "[db]") {
  TempDir tmp;
  const auto path = tmp.file("held.db");
  auto db = Database::open(path);
  RunWriter w(db, test::sample_info());
  w.set_lock_wait_limit(0.3);
  w.scalar(1, 1, "a", 1.0);
  auto other = Database::open(path);
  other.exec("PRAGMA busy_timeout = 0");
  sqlite3_busy_timeout(db.handle(), 50);
  other.exec("BEGIN IMMEDIATE");
  CHECK_NOTHROW(w.flush(1));
  // finish waits out the lock, up to the limit, then fails with what SQLite said.
  CHECK_THROWS_WITH(w.finish(RunStatus::Finished, "", 1), Catch::StartsWith(path + ": ") && Catch::Contains("locked"));
  other.exec("ROLLBACK");
  // What the failing finish could not write is still buffered: a later finish writes it.
  w.finish(RunStatus::Finished, "", 1);
  CHECK(test::integer(db, "SELECT count(*) FROM scalars") == 1);
  CHECK(test::text(db, "SELECT status FROM runs") == "finished");
}
