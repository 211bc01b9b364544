#include <siglab/db/run_keys.hpp>

#include <sqlite3.h>

#include <chrono>

#include <siglab/db/sqlite_stmt.hpp>

namespace siglab::db {

CellRuns cell_runs(const Database& db, const std::string& run_key) {
  detail::Stmt s(db.handle(), db.path(),
                 "SELECT status, COALESCE(failure_reason, '') FROM runs WHERE run_key = ?1 ORDER BY run_id");
  s.bind(1, std::string_view(run_key));
  CellRuns c;
  while (s.step()) {
    ++c.attempts;
    c.latest_status = s.column_text(0);
    c.latest_reason = s.column_text(1);
    if (c.latest_status == "finished") c.finished = true;
  }
  return c;
}

int64_t fail_running_runs(Database& db, const std::string& run_key, const std::string& reason) {
  using namespace std::chrono;
  const double now = duration<double>(system_clock::now().time_since_epoch()).count();
  detail::Stmt s(db.handle(), db.path(),
                 "UPDATE runs SET status = 'failed', failure_reason = ?2, finished_at = ?3 "
                 "WHERE run_key = ?1 AND status = 'running'");
  s.bind(1, std::string_view(run_key));
  s.bind(2, std::string_view(reason));
  s.bind(3, now);
  s.step();
  return sqlite3_changes64(db.handle());
}

}  // namespace siglab::db
