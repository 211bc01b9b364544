// merge_file: ids remapped, idempotent by run_uuid, one transaction per file, refusals, a v1
// source, and a clean integrity_check / foreign_key_check afterwards.
#include <catch2/catch.hpp>

#include <siglab/db/merge.hpp>
#include <siglab/db/migrations.hpp>
#include <siglab/db/run_keys.hpp>
#include "db_test_support.hpp"

using namespace siglab::db;
using siglab::db::test::TempDir;

namespace {

// One run per file, with points under two keys, an event, episodes and a timing. Files made
// separately number everything from 1, so merging must remap.
void write_cell(const std::string& path, const std::string& experiment, uint64_t seed, const std::string& key,
                const std::vector<std::string>& metric_names) {
  auto db = Database::open(path);
  RunInfo info = test::sample_info(experiment);
  info.seed = seed;
  info.run_key = key;
  RunWriter w(db, info);
  for (int t = 1; t <= 3; ++t)
    for (const auto& m : metric_names) w.scalar(t * 100, t * 100, m, double(seed * 10 + t));
  w.event(200, 200, "switch", R"({"mu":0.1})");
  w.episode(300, 300, EpisodeKind::Eval, -1.0 * double(seed), 50, true);
  w.episode(300, 300, EpisodeKind::Eval, -2.0, 50, false);
  w.timing(300, "env", 0.5);
  w.finish(RunStatus::Finished, "", 300);
}

long long count(const Database& db, const std::string& table) {
  return test::integer(db, "SELECT count(*) FROM " + table);
}

}  // namespace

TEST_CASE("merging per-run files remaps ids, keeps every row, and is idempotent", "[db][merge]") {
  TempDir tmp;
  // Different key orders per file: key_id 1 means L_a in one file and L_b in the other.
  write_cell(tmp.file("a.db"), "grid", 1, "k1", {"L_a", "L_b"});
  write_cell(tmp.file("b.db"), "grid", 2, "k2", {"L_b", "L_c"});
  write_cell(tmp.file("c.db"), "other", 3, "k3", {"L_a"});
  auto out = Database::open(tmp.file("out.db"));
  MergeStats total;
  for (const char* f : {"a.db", "b.db", "c.db"}) total += merge_file(out, tmp.file(f));
  CHECK(total.runs_added == 3);
  CHECK(total.runs_present == 0);
  CHECK(total.scalar_points == 15);
  CHECK(total.events == 3);
  CHECK(total.episodes == 6);
  CHECK(total.timings == 3);
  CHECK(count(out, "runs") == 3);
  CHECK(count(out, "experiments") == 2);
  CHECK(count(out, "metric_keys") == 3);
  // Values land under the right names and runs.
  CHECK(test::rows(out, "SELECT r.seed, s.key, s.timestep, s.value FROM scalars s JOIN runs r USING (run_id) "
                        "WHERE s.key = 'L_b' ORDER BY r.seed, s.timestep") ==
        std::vector<std::vector<std::string>>{{"1", "L_b", "100", "11.0"}, {"1", "L_b", "200", "12.0"},
                                              {"1", "L_b", "300", "13.0"}, {"2", "L_b", "100", "21.0"},
                                              {"2", "L_b", "200", "22.0"}, {"2", "L_b", "300", "23.0"}});
  CHECK(test::text(out, "SELECT x.name FROM runs r JOIN experiments x USING (experiment_id) WHERE r.seed = 3") ==
        "other");
  CHECK(test::text(out, "SELECT run_key FROM runs WHERE seed = 2") == "k2");
  CHECK(cell_runs(out, "k2").finished);
  const std::string before = test::text(out, "SELECT group_concat(run_uuid) FROM runs");
  CHECK(integrity_problems(out).empty());

  // Twice: nothing new.
  MergeStats again;
  for (const char* f : {"a.db", "b.db", "c.db"}) again += merge_file(out, tmp.file(f));
  CHECK(again.runs_added == 0);
  CHECK(again.runs_present == 3);
  CHECK(again.scalar_points + again.events + again.episodes + again.timings == 0);
  CHECK(count(out, "runs") == 3);
  CHECK(count(out, "scalar_points") == 15);
  CHECK(count(out, "episodes") == 6);
  CHECK(test::text(out, "SELECT group_concat(run_uuid) FROM runs") == before);
  CHECK(test::text(out, "PRAGMA integrity_check") == "ok");
  CHECK(test::rows(out, "PRAGMA foreign_key_check").empty());
  CHECK(integrity_problems(out).empty());
  // The views read merged runs like any other.
  CHECK(test::integer(out, "SELECT count(*) FROM v_eval") == 3);
}

TEST_CASE("merge refuses a newer schema, a foreign file, a missing file and the target itself", "[db][merge]") {
  TempDir tmp;
  auto out = Database::open(tmp.file("out.db"));
  using Catch::Contains;
  {
    sqlite3* raw = nullptr;
    REQUIRE(sqlite3_open(tmp.file("newer.db").c_str(), &raw) == SQLITE_OK);
    sqlite3_exec(raw, "CREATE TABLE future(x); PRAGMA user_version = 9;", nullptr, nullptr, nullptr);
    sqlite3_close(raw);
    REQUIRE(sqlite3_open(tmp.file("foreign.db").c_str(), &raw) == SQLITE_OK);
    sqlite3_exec(raw, "CREATE TABLE t(x);", nullptr, nullptr, nullptr);
    sqlite3_close(raw);
  }
  CHECK_THROWS_WITH(merge_file(out, tmp.file("newer.db")), Contains("version 9 is newer"));
  CHECK_THROWS_WITH(merge_file(out, tmp.file("foreign.db")), Contains("not a siglab database"));
  CHECK_THROWS_WITH(merge_file(out, tmp.file("missing.db")), Contains("no such file"));
  CHECK_THROWS_WITH(merge_file(out, tmp.file("out.db")), Contains("merge target itself"));
  CHECK(count(out, "runs") == 0);
  // A refused file leaves the target usable for the next one.
  write_cell(tmp.file("a.db"), "grid", 1, "k1", {"L"});
  CHECK(merge_file(out, tmp.file("a.db")).runs_added == 1);
}

TEST_CASE("a version-1 file is migrated on open, and merges column by column", "[db][merge]") {
  TempDir tmp;
  const auto v1 = tmp.file("v1.db");
  {
    // Build a file exactly as siglab 1 did: only the first migration.
    sqlite3* raw = nullptr;
    REQUIRE(sqlite3_open(v1.c_str(), &raw) == SQLITE_OK);
    const std::string sql(detail::schema_v1_sql());
    REQUIRE(sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK);
    REQUIRE(sqlite3_exec(raw,
                         "INSERT INTO experiments(name) VALUES ('old');"
                         "INSERT INTO runs(run_uuid, experiment_id, algorithm, env, seed, config_json, plugins, "
                         "started_at, heartbeat_at, status, generator) VALUES ('u-old', 1, 'sac', 'lift', 5, "
                         "'{\"generator\":{\"config\":{\"avm\":true}}}', '[]', 0, 0, 'finished', 'sig');",
                         nullptr, nullptr, nullptr) == SQLITE_OK);
    sqlite3_close(raw);
  }
  auto out = Database::open(tmp.file("out.db"));
  CHECK(merge_file(out, v1).runs_added == 1);  // source read as it is (v1), not migrated
  CHECK(test::rows(out, "SELECT run_key, avm FROM runs") == std::vector<std::vector<std::string>>{{"NULL", "1"}});
  {
    auto old = Database::open(v1, OpenMode::ReadOnly);
    CHECK(old.schema_version() == 1);
  }
  auto migrated = Database::open(v1);  // read-write open migrates 1 -> 3 in place
  CHECK(migrated.schema_version() == Database::current_schema_version());
  CHECK(test::rows(migrated, "SELECT run_uuid, run_key, avm, mcac FROM runs") ==
        std::vector<std::vector<std::string>>{{"u-old", "NULL", "1", "NULL"}});
  CHECK(test::integer(migrated, "SELECT with_n FROM v_avm_ablation") == 1);  // the new views see it
  CHECK(test::text(migrated, "PRAGMA integrity_check") == "ok");
}

TEST_CASE("runs by key: finished, failed attempts, closing a dead run", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("k.db"));
  RunInfo info = test::sample_info();
  info.run_key = "cell";
  {
    RunWriter w(db, info);
    w.finish(RunStatus::Failed, "diverged", 10);
  }
  auto c = cell_runs(db, "cell");
  CHECK(c.attempts == 1);
  CHECK_FALSE(c.finished);
  CHECK(c.latest_reason == "diverged");
  RunWriter dead(db, info);  // stays 'running', as after SIGKILL
  dead.flush(0);
  CHECK(cell_runs(db, "cell").latest_status == "running");
  CHECK(fail_running_runs(db, "cell", "killed by signal 9") == 1);
  CHECK(cell_runs(db, "cell").latest_reason == "killed by signal 9");
  CHECK(fail_running_runs(db, "cell", "again") == 0);
  CHECK(cell_runs(db, "other").attempts == 0);
}
