// Database::open: migration, idempotent reopen, refusal of newer/foreign files, read-only mode.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <siglab/db/migrations.hpp>
#include "db_test_support.hpp"

using namespace siglab::db;
using siglab::db::test::TempDir;

namespace {

// The public contract: every name users script against, with the columns they may select.
const std::vector<std::pair<std::string, std::string>> kPublicNames = {
    {"experiments", "experiment_id, name, description, created_at"},
    {"runs",
     "run_id, run_uuid, experiment_id, algorithm, env, generator, seed, config_json, plugins, host, "
     "git_revision, host_version, command_line, switch_mode, status, failure_reason, started_at, "
     "finished_at, heartbeat_at, env_steps, total_timesteps, run_key, mcac, avm"},
    {"scalars", "run_id, timestep, env_steps, key, value"},
    {"events", "run_id, timestep, env_steps, kind, payload"},
    {"episodes", "run_id, timestep, env_steps, kind, return, length, success"},
    {"timings", "run_id, timestep, phase, seconds"},
    {"metric_keys", "key_id, name"},
    {"task_thresholds", "env, success_threshold"},
    {"settings", "stale_after_s, default_success_threshold"},
    {"run_status",
     "run_id, run_uuid, experiment, algorithm, env, generator, switch_mode, seed, status, "
     "stored_status, heartbeat_age_s, failure_reason, started_at, finished_at, heartbeat_at, "
     "env_steps, total_timesteps, run_key, mcac, avm"},
    {"v_eval", "run_id, eval_round, timestep, env_steps, mean_return, std_return, success_rate, n_episodes"},
    {"v_env_steps", "run_id, algorithm, env, generator, switch_mode, seed, status, env_steps, "
                    "total_timesteps, switch_timestep, switch_env_steps"},
    {"v_steps_to_threshold", "run_id, algorithm, env, generator, switch_mode, seed, status, "
                             "threshold, timestep, env_steps, reached"},
    {"v_reduction_ratio", "experiment_id, experiment, algorithm, env, generator, switch_mode, k0, k1, "
                          "delta, n0, n0_success, n1, n1_success, mcac, avm, k0_se, k1_se"},
    {"v_switch_ablation",
     "experiment, algorithm, env, generator, fixed_n, fixed_switch_timestep, fixed_env_steps, "
     "fixed_success_rate, adaptive_n, adaptive_switch_timestep, adaptive_env_steps, "
     "adaptive_success_rate"},
    {"v_curve", "algorithm, env, generator, switch_mode, timestep, env_steps, n_seeds, mean_success, "
                "stderr_success, mean_return, stderr_return, mcac, avm"},
    {"v_avm_ablation", "experiment, algorithm, mcac, env, generator, switch_mode, with_n, with_success, "
                       "with_kappa, with_env_steps_to_threshold, with_env_steps_to_threshold_se, without_n, "
                       "without_success, without_kappa, without_env_steps_to_threshold, "
                       "without_env_steps_to_threshold_se, with_switch_timestep, with_no_switch, "
                       "without_switch_timestep, without_no_switch"},
    {"v_sig_levels", "run_id, timestep, env_steps, level, reward, imagined_share, recall, precision, "
                     "imagined_per_step, heldout_per_step, predicted_per_step, correct_per_step"},
    {"v_sig_imagination", "run_id, timestep, env_steps, trajectories_per_step, transitions_per_step, "
                          "terminal_share, rejected_share, rejected_uncertain_per_step, "
                          "rejected_nonfinite_per_step, rejected_out_of_bounds_per_step, "
                          "truncated_uncertain_per_step, clipped_steps_per_step"},
};

void make_raw_file(const std::string& path, const std::string& sql) {
  sqlite3* raw = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &raw) == SQLITE_OK);
  REQUIRE(sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(raw);
}

}  // namespace

TEST_CASE("open creates every public table and view with its columns", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("x.db"));
  CHECK(db.schema_version() == Database::current_schema_version());
  CHECK(Database::current_schema_version() == 3);
  for (const auto& [name, columns] : kPublicNames) {
    INFO(name);
    CHECK_NOTHROW(test::rows(db, "SELECT " + columns + " FROM " + name + " LIMIT 0"));
  }
  CHECK(test::text(db, "PRAGMA journal_mode") == "wal");
  CHECK(test::integer(db, "PRAGMA foreign_keys") == 1);
  CHECK(test::integer(db, "PRAGMA synchronous") == 1);  // NORMAL
  CHECK(test::integer(db, "PRAGMA busy_timeout") == 10000);
  CHECK(test::text(db, "PRAGMA integrity_check") == "ok");
}

TEST_CASE("reopening a current database changes nothing", "[db]") {
  TempDir tmp;
  const auto path = tmp.file("x.db");
  std::string schema_before;
  {
    auto db = Database::open(path);
    db.exec("INSERT INTO experiments(name) VALUES ('kept')");
    schema_before = test::text(db, "SELECT group_concat(sql, ';') FROM sqlite_schema");
  }
  for (int i = 0; i < 3; ++i) {
    auto db = Database::open(path);
    CHECK(db.schema_version() == 3);
    CHECK(test::text(db, "SELECT group_concat(sql, ';') FROM sqlite_schema") == schema_before);
    CHECK(test::integer(db, "SELECT count(*) FROM settings") == 1);
    CHECK(test::text(db, "SELECT name FROM experiments") == "kept");
  }
}

TEST_CASE("eight connections migrating one new file at once agree", "[db]") {
  TempDir tmp;
  const auto path = tmp.file("race.db");
  std::vector<std::thread> threads;
  std::mutex mu;
  std::vector<std::string> errors;
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back([&] {
      try {
        auto db = Database::open(path);
      } catch (const std::exception& e) {
        std::lock_guard lock(mu);
        errors.emplace_back(e.what());
      }
    });
  }
  for (auto& t : threads) t.join();
  CHECK(errors == std::vector<std::string>{});
  auto db = Database::open(path);
  CHECK(test::integer(db, "SELECT count(*) FROM settings") == 1);
  CHECK(test::integer(db, "SELECT count(*) FROM sqlite_schema WHERE name = 'runs'") == 1);
}

TEST_CASE("eight processes opening one new file at once all succeed", "[db]") {
  // Five rounds, each on a new file: the race this guards (the version and the tables read from
  // two snapshots, so a migration committed between them looked like a foreign database) lost
  // about one round in nine before it was fixed.
  TempDir tmp;
  for (int round = 0; round < 5; ++round) {
    INFO("round " << round);
    const auto path = tmp.file("procs" + std::to_string(round) + ".db");
    std::vector<pid_t> children;
    for (int i = 0; i < 8; ++i) {
      const pid_t pid = ::fork();
      REQUIRE(pid >= 0);
      if (pid == 0) {
        try {
          auto db = Database::open(path);
          RunWriter w(db, test::sample_info());
          w.finish(RunStatus::Finished, "", 0);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "%s\n", e.what());
          ::_exit(1);
        }
        ::_exit(0);
      }
      children.push_back(pid);
    }
    int ok = 0;
    for (pid_t pid : children) {
      int status = 0;
      ::waitpid(pid, &status, 0);
      ok += WIFEXITED(status) && WEXITSTATUS(status) == 0;
    }
    CHECK(ok == 8);
    auto db = Database::open(path);
    CHECK(test::integer(db, "SELECT count(*) FROM runs WHERE status = 'finished'") == 8);
    CHECK(test::integer(db, "SELECT count(*) FROM experiments") == 1);
  }
}

TEST_CASE("a database written by a newer schema is refused and left alone", "[db]") {
  TempDir tmp;
  const auto path = tmp.file("newer.db");
  make_raw_file(path, "CREATE TABLE future(x); PRAGMA user_version = 7;");
  for (auto mode : {OpenMode::ReadWrite, OpenMode::ReadOnly}) {
    try {
      Database::open(path, mode);
      FAIL("newer schema accepted");
    } catch (const DbError& e) {
      CHECK(std::string(e.what()) ==
            path + ": database schema version 7 is newer than this siglab (3); upgrade siglab");
    }
  }
  sqlite3* raw = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &raw) == SQLITE_OK);
  CHECK(test::rows(raw, "PRAGMA user_version")[0][0] == "7");
  CHECK(test::rows(raw, "PRAGMA journal_mode")[0][0] == "delete");  // not switched to WAL
  sqlite3_close(raw);
}

TEST_CASE("a foreign SQLite file with tables but no version is not migrated", "[db]") {
  TempDir tmp;
  const auto path = tmp.file("foreign.db");
  make_raw_file(path, "CREATE TABLE mine(x);");
  CHECK_THROWS_WITH(Database::open(path), Catch::StartsWith(path + ": not a siglab database"));
}

TEST_CASE("a file that is not a database is refused with its name", "[db]") {
  TempDir tmp;
  const auto path = tmp.file("junk.db");
  { std::FILE* f = std::fopen(path.c_str(), "w"); std::fputs("this is not sqlite, not at all....", f); std::fclose(f); }
  CHECK_THROWS_WITH(Database::open(path), Catch::StartsWith(path + ": "));
  CHECK_THROWS_WITH(Database::open(tmp.file("missing/none.db")), Catch::StartsWith(tmp.file("missing/none.db") + ": "));
}

TEST_CASE("read-only open reads but cannot write, and never migrates", "[db]") {
  TempDir tmp;
  const auto path = tmp.file("ro.db");
  { auto db = Database::open(path); db.exec("INSERT INTO experiments(name) VALUES ('e')"); }

  auto ro = Database::open(path, OpenMode::ReadOnly);
  CHECK(test::text(ro, "SELECT name FROM experiments") == "e");
  CHECK_THROWS_WITH(ro.exec("INSERT INTO experiments(name) VALUES ('f')"),
                    Catch::StartsWith(path + ": ") && Catch::Contains("readonly"));
  CHECK_THROWS_AS(RunWriter(ro, test::sample_info()), DbError);

  // An empty file is refused read-only (nothing of siglab's to read), and stays empty: read-only
  // never creates tables.
  const auto empty = tmp.file("empty.db");
  make_raw_file(empty, "PRAGMA user_version = 0;");
  CHECK_THROWS_WITH(Database::open(empty, OpenMode::ReadOnly), empty + ": not a siglab database (it is empty)");
  auto rw_empty = Database::open(empty);  // a writer makes it siglab's
  CHECK(rw_empty.schema_version() == Database::current_schema_version());
}

TEST_CASE("errors from exec name the file", "[db]") {
  TempDir tmp;
  const auto path = tmp.file("e.db");
  auto db = Database::open(path);
  CHECK_THROWS_WITH(db.exec("SELECT * FROM no_such_table"),
                    Catch::StartsWith(path + ": ") && Catch::Contains("no_such_table"));
  // STRICT and CHECK constraints hold.
  CHECK_THROWS_AS(db.exec("INSERT INTO experiments(name, created_at) VALUES ('x', 'yesterday')"), DbError);
}

TEST_CASE("a moved Database keeps its connection", "[db]") {
  TempDir tmp;
  auto a = Database::open(tmp.file("m.db"));
  Database b = std::move(a);
  CHECK(b.schema_version() == 3);
  a = Database::open(tmp.file("n.db"));
  CHECK(a.path() == tmp.file("n.db"));
}

TEST_CASE("the embedded schema is schemas/experiment.sql as it is now", "[db]") {
  std::ifstream f(std::string(SIGLAB_TEST_SOURCE_DIR) + "/schemas/experiment.sql", std::ios::binary);
  REQUIRE(f);
  std::stringstream text;
  text << f.rdbuf();
  CHECK(detail::schema_v1_sql() == text.str());
  // Steps are contiguous from 0, so every older file has a path to the current version.
  int from = 0;
  for (const auto& m : detail::migrations()) CHECK(m.from == from++);
  CHECK(from == Database::current_schema_version());
}

TEST_CASE("deleting a run deletes its rows, and orphan rows are refused", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("fk.db"));
  int64_t run = 0;
  {
    RunWriter w(db, test::sample_info());
    run = w.run_id();
    w.scalar(1, 1, "a", 1.0);
    w.event(1, 1, "switch", "{}");
    w.episode(1, 1, EpisodeKind::Eval, 1.0, 1, true);
    w.timing(1, "env", 0.1);
    w.finish(RunStatus::Finished, "", 1);
  }
  CHECK_THROWS_AS(db.exec("INSERT INTO events(run_id, timestep, env_steps, kind) VALUES (999, 0, 0, 'x')"),
                  DbError);
  db.exec("DELETE FROM runs WHERE run_id = " + std::to_string(run));
  for (const char* t : {"scalar_points", "events", "episodes", "timings"}) {
    INFO(t);
    CHECK(test::integer(db, std::string("SELECT count(*) FROM ") + t) == 0);
  }
  db.exec("INSERT INTO task_thresholds(env) VALUES ('push')");
  CHECK(test::real(db, "SELECT success_threshold FROM task_thresholds WHERE env = 'push'") == 0.8);
}
