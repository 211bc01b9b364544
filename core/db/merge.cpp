// merge_file: ATTACH one source at a time (SQLite attaches at most 10 by default), copy its new
// runs through a temporary id map, DETACH. Ids are remapped because every file numbers its runs,
// experiments and metric keys from 1; run_uuid is the only key that means the same in two files.
#include <siglab/db/merge.hpp>

#include <sqlite3.h>

#include <filesystem>
#include <set>

#include <siglab/db/sqlite_stmt.hpp>

namespace siglab::db {

namespace {

// Column names of a table in one attached schema (generated columns are not listed, and are
// never copied: they are computed from the copied ones).
std::set<std::string> columns(sqlite3* db, const std::string& path, const std::string& schema,
                              const std::string& table) {
  detail::Stmt s(db, path, "SELECT name FROM pragma_table_info(?1, ?2)");
  s.bind(1, std::string_view(table));
  s.bind(2, std::string_view(schema));
  std::set<std::string> out;
  while (s.step()) out.insert(s.column_text(0));
  return out;
}

// "a, b, c" with each column prefixed by `alias.`, over the columns both files have, minus the
// ones the caller remaps. Both sides list the same names in the same order.
std::string shared_columns(sqlite3* db, const std::string& path, const std::string& table,
                           const std::set<std::string>& remapped, const std::string& alias) {
  const auto in_main = columns(db, path, "main", table);
  std::string out;
  for (const auto& c : columns(db, path, "src", table)) {
    if (remapped.count(c) != 0 || in_main.count(c) == 0) continue;
    out += (out.empty() ? "" : ", ") + (alias.empty() ? c : alias + "." + c);
  }
  return out;
}

int64_t exec_count(sqlite3* db, const std::string& path, const std::string& sql) {
  detail::exec(db, path, sql);
  return sqlite3_changes64(db);
}

// Copies the rows of a per-run child table for the mapped runs, in the source's row order so
// that event and episode ids keep their relative order.
int64_t copy_children(sqlite3* db, const std::string& path, const std::string& table,
                      const std::string& id_column) {
  std::set<std::string> remapped{"run_id"};
  if (!id_column.empty()) remapped.insert(id_column);
  const std::string target_cols = shared_columns(db, path, table, remapped, "");
  const std::string source_cols = shared_columns(db, path, table, remapped, "c");
  return exec_count(db, path,
                    "INSERT INTO main." + table + "(run_id, " + target_cols + ") SELECT m.dst_id, " +
                        source_cols + " FROM src." + table +
                        " c JOIN temp.merge_runs m ON m.src_id = c.run_id ORDER BY c.rowid");
}

void check_source(const std::string& into, const std::string& source) {
  std::error_code ec;
  if (!std::filesystem::exists(source, ec)) throw DbError(source + ": no such file");
  if (std::filesystem::equivalent(into, source, ec)) {
    throw DbError(source + ": is the merge target itself");
  }
  // Opening read-only refuses a newer schema, or a file that is not siglab's, without touching it.
  const auto probe = Database::open(source, OpenMode::ReadOnly);
  // A damaged input is named before anything is copied, so the message does not blame the target.
  detail::Stmt check(probe.handle(), probe.path(), "PRAGMA quick_check(3)");
  std::string problems;
  while (check.step())
    if (const std::string line = check.column_text(0); line != "ok") problems += (problems.empty() ? "" : "; ") + line;
  if (!problems.empty()) throw DbError(source + ": damaged (quick_check: " + problems + "); nothing merged from it");
}

MergeStats copy_attached(sqlite3* db, const std::string& path) {
  MergeStats st;
  detail::exec(db, path,
               "INSERT INTO main.experiments(name, description, created_at) "
               "SELECT name, description, created_at FROM src.experiments WHERE true "
               "ON CONFLICT(name) DO NOTHING");
  detail::exec(db, path,
               "INSERT INTO main.metric_keys(name) SELECT name FROM src.metric_keys WHERE true "
               "ON CONFLICT(name) DO NOTHING");
  detail::exec(db, path,
               "INSERT INTO main.task_thresholds(env, success_threshold) "
               "SELECT env, success_threshold FROM src.task_thresholds WHERE true "
               "ON CONFLICT(env) DO NOTHING");
  detail::exec(db, path,
               "CREATE TEMP TABLE merge_runs(src_id INTEGER PRIMARY KEY, dst_id INTEGER)");
  const int64_t new_runs = exec_count(db, path,
      "INSERT INTO temp.merge_runs(src_id) SELECT run_id FROM src.runs "
      "WHERE run_uuid NOT IN (SELECT run_uuid FROM main.runs)");
  // A finished cell is one result however often it was run: a second finished copy stays out.
  // (Files from before sweeps, schema 1, have no run_key.)
  if (columns(db, path, "src", "runs").count("run_key") != 0)
    st.cells_present = exec_count(db, path,
      "DELETE FROM temp.merge_runs WHERE src_id IN (SELECT s.run_id FROM src.runs s "
      "WHERE s.status = 'finished' AND s.run_key IS NOT NULL AND EXISTS (SELECT 1 FROM main.runs r "
      "WHERE r.run_key = s.run_key AND r.status = 'finished'))");
  {
    detail::Stmt total(db, path, "SELECT count(*) FROM src.runs");
    total.step();
    st.runs_present = total.column_int64(0) - new_runs;
  }  // finalized here: an open statement would keep the temp table locked for DROP below
  const std::set<std::string> run_remapped{"run_id", "experiment_id"};
  st.runs_added = exec_count(db, path,
      "INSERT INTO main.runs(experiment_id, " + shared_columns(db, path, "runs", run_remapped, "") +
      ") SELECT me.experiment_id, " + shared_columns(db, path, "runs", run_remapped, "s") +
      " FROM src.runs s JOIN temp.merge_runs m ON m.src_id = s.run_id"
      " JOIN src.experiments se ON se.experiment_id = s.experiment_id"
      " JOIN main.experiments me ON me.name = se.name ORDER BY s.run_id");
  detail::exec(db, path,
               "UPDATE temp.merge_runs SET dst_id = (SELECT r.run_id FROM main.runs r "
               "JOIN src.runs s ON s.run_uuid = r.run_uuid WHERE s.run_id = merge_runs.src_id)");
  st.scalar_points = exec_count(db, path,
      "INSERT INTO main.scalar_points(run_id, key_id, timestep, env_steps, value) "
      "SELECT m.dst_id, mk.key_id, p.timestep, p.env_steps, p.value FROM src.scalar_points p "
      "JOIN temp.merge_runs m ON m.src_id = p.run_id "
      "JOIN src.metric_keys sk ON sk.key_id = p.key_id "
      "JOIN main.metric_keys mk ON mk.name = sk.name");
  st.events = copy_children(db, path, "events", "event_id");
  st.episodes = copy_children(db, path, "episodes", "episode_id");
  st.timings = copy_children(db, path, "timings", "");
  detail::exec(db, path, "DROP TABLE temp.merge_runs");
  return st;
}

}  // namespace

MergeStats merge_file(Database& into, const std::string& source) {
  check_source(into.path(), source);
  sqlite3* db = into.handle();
  const std::string& path = into.path();
  {
    detail::Stmt attach(db, path, "ATTACH DATABASE ?1 AS src");
    attach.bind(1, std::string_view(source));
    attach.step();
  }
  MergeStats st;
  try {
    detail::exec(db, path, "BEGIN IMMEDIATE");
    try {
      st = copy_attached(db, path);
      detail::exec(db, path, "COMMIT");
    } catch (...) {
      // The temp map was created inside the transaction, so the rollback removes it too.
      sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  } catch (const DbError& e) {
    sqlite3_exec(db, "DETACH DATABASE src", nullptr, nullptr, nullptr);
    throw DbError(source + ": not merged into " + path + ": " + e.what());
  }
  detail::exec(db, path, "DETACH DATABASE src");
  return st;
}

std::vector<std::string> integrity_problems(Database& db) {
  std::vector<std::string> out;
  detail::Stmt ic(db.handle(), db.path(), "PRAGMA integrity_check");
  while (ic.step()) {
    const std::string line = ic.column_text(0);
    if (line != "ok") out.push_back("integrity_check: " + line);
  }
  detail::Stmt fk(db.handle(), db.path(), "PRAGMA foreign_key_check");
  while (fk.step()) {
    out.push_back("foreign_key_check: " + fk.column_text(0) + " row " + fk.column_text(1) +
                  " refers to a missing " + fk.column_text(2) + " row");
  }
  return out;
}

}  // namespace siglab::db
