// Resuming a run from a checkpoint, on the database side: which rows a checkpoint covers, and
// putting the run's row back to work with the rows written after its checkpoint removed, so the
// continuation's rows are the only ones past it (the tables then match an uninterrupted run).
#include <sqlite3.h>

#include <chrono>

#include <siglab/db/experiment_db.hpp>
#include <siglab/db/sqlite_stmt.hpp>

namespace siglab::db {

namespace {

int64_t max_of(sqlite3* db, const std::string& path, const char* sql, int64_t run_id) {
  detail::Stmt s(db, path, sql);
  s.bind(1, run_id);
  s.step();
  return s.column_is_null(0) ? 0 : s.column_int64(0);
}

}  // namespace

StoredRun stored_run(const Database& db, int64_t run_id) {
  detail::Stmt s(db.handle(), db.path(),
                 "SELECT status, config_json, plugins, COALESCE(run_key, ''), env_steps FROM runs WHERE run_id = ?1");
  s.bind(1, run_id);
  if (!s.step()) throw DbError(db.path() + ": no run with run_id " + std::to_string(run_id));
  StoredRun r;
  r.run_id = run_id;
  r.status = s.column_text(0);
  r.config_json = s.column_text(1);
  r.plugins_json = s.column_text(2);
  r.run_key = s.column_text(3);
  r.env_steps = s.column_int64(4);
  return r;
}

int64_t latest_unfinished_run(const Database& db, const std::string& run_key) {
  detail::Stmt s(db.handle(), db.path(),
                 "SELECT run_id, status FROM runs WHERE run_key = ?1 ORDER BY run_id DESC LIMIT 1");
  s.bind(1, std::string_view(run_key));
  if (!s.step() || s.column_text(1) == "finished") return 0;
  return s.column_int64(0);
}

RowMarks row_marks(sqlite3* db, const std::string& path, int64_t run_id) {
  RowMarks m;
  m.event_id = max_of(db, path, "SELECT max(event_id) FROM events WHERE run_id = ?1", run_id);
  m.episode_id = max_of(db, path, "SELECT max(episode_id) FROM episodes WHERE run_id = ?1", run_id);
  m.timing_rowid = max_of(db, path, "SELECT max(rowid) FROM timings WHERE run_id = ?1", run_id);
  return m;
}

void resume_run(Database& db, int64_t run_id, const RowMarks& marks, int64_t timestep, int64_t env_steps,
                const std::string& payload_json) {
  if (stored_run(db, run_id).status == "finished")
    throw DbError(db.path() + ": run " + std::to_string(run_id) + " has finished; there is nothing to resume");
  using namespace std::chrono;
  const double now = duration<double>(system_clock::now().time_since_epoch()).count();
  sqlite3* h = db.handle();
  const std::string& path = db.path();
  detail::exec(h, path, "BEGIN IMMEDIATE");
  try {
    auto run = [&](const char* sql, int64_t mark) {
      detail::Stmt s(h, path, sql);
      s.bind(1, run_id);
      s.bind(2, mark);
      s.step();
    };
    run("DELETE FROM events WHERE run_id = ?1 AND event_id > ?2 AND kind <> 'resume'", marks.event_id);
    run("DELETE FROM episodes WHERE run_id = ?1 AND episode_id > ?2", marks.episode_id);
    run("DELETE FROM timings WHERE run_id = ?1 AND rowid > ?2", marks.timing_rowid);
    run("DELETE FROM scalar_points WHERE run_id = ?1 AND timestep > ?2", marks.scalars_through);
    detail::Stmt row(h, path,
                     "UPDATE runs SET status = 'running', failure_reason = NULL, finished_at = NULL, "
                     "heartbeat_at = ?2, env_steps = ?3 WHERE run_id = ?1");
    row.bind(1, run_id);
    row.bind(2, now);
    row.bind(3, env_steps);
    row.step();
    detail::Stmt event(h, path,
                       "INSERT INTO events(run_id, timestep, env_steps, kind, payload) VALUES (?1, ?2, ?3, 'resume', ?4)");
    event.bind(1, run_id);
    event.bind(2, timestep);
    event.bind(3, env_steps);
    event.bind(4, std::string_view(payload_json));
    event.step();
    detail::exec(h, path, "COMMIT");
  } catch (...) {
    sqlite3_exec(h, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

}  // namespace siglab::db
