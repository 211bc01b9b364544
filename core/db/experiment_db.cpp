// Database: open a file with siglab's connection settings and bring its schema up to date.
#include "db/experiment_db.hpp"

#include <sqlite3.h>

#include <utility>

#include "db/migrations.hpp"
#include "db/sqlite_stmt.hpp"

namespace siglab::db {

namespace {

int read_user_version(sqlite3* db, const std::string& path) {
  detail::Stmt s(db, path, "PRAGMA user_version");
  s.step();
  return static_cast<int>(s.column_int64(0));
}

void refuse_if_newer(int version, const std::string& path) {
  if (version > detail::current_schema_version()) {
    throw DbError(path + ": database schema version " + std::to_string(version) +
                  " is newer than this siglab (" +
                  std::to_string(detail::current_schema_version()) + "); upgrade siglab");
  }
}

// WAL is a property of the file: set it once (it needs a moment of exclusive access), and only
// check it on later opens.
void ensure_wal(sqlite3* db, const std::string& path) {
  detail::Stmt get(db, path, "PRAGMA journal_mode");
  get.step();
  if (get.column_text(0) == "wal") return;
  get.reset();
  detail::Stmt set(db, path, "PRAGMA journal_mode=WAL");
  set.step();
  const std::string mode = set.column_text(0);
  // In-memory databases cannot be WAL; they report "memory" and are fine for what they are.
  if (mode != "wal" && mode != "memory") {
    throw DbError(path + ": cannot switch to WAL journal mode (got '" + mode +
                  "'); is the file on a network filesystem?");
  }
}

// Runs every pending migration in one write transaction, so a crash or a second process never
// sees a half-built schema. The version is re-read under the write lock: two runs of a sweep
// starting at the same moment must not both create the tables.
void migrate(sqlite3* db, const std::string& path) {
  if (read_user_version(db, path) == detail::current_schema_version()) return;
  detail::exec(db, path, "BEGIN IMMEDIATE");
  try {
    int version = read_user_version(db, path);
    refuse_if_newer(version, path);
    if (version == 0) {
      detail::Stmt n(db, path, "SELECT count(*) FROM sqlite_schema WHERE name NOT LIKE 'sqlite_%'");
      n.step();
      if (n.column_int64(0) != 0) {
        throw DbError(path + ": not a siglab database (it has tables but user_version 0)");
      }
    }
    for (const auto& m : detail::migrations()) {
      if (m.from < version) continue;
      detail::exec(db, path, m.sql());
      detail::exec(db, path, "PRAGMA user_version = " + std::to_string(m.from + 1));
      version = m.from + 1;
    }
    detail::exec(db, path, "COMMIT");
  } catch (...) {
    sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

}  // namespace

Database Database::open(const std::string& path, OpenMode mode) {
  const int flags = mode == OpenMode::ReadOnly ? SQLITE_OPEN_READONLY
                                               : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string why = raw != nullptr ? sqlite3_errmsg(raw) : sqlite3_errstr(rc);
    sqlite3_close(raw);
    throw DbError(path + ": cannot open (" + why + ")");
  }
  Database d(raw, path);  // owns the handle from here on, also when a step below throws
  sqlite3_extended_result_codes(raw, 1);
  // Waiting beats failing: another run's writer holds the lock for one short batch at a time.
  sqlite3_busy_timeout(raw, 10000);
  d.exec("PRAGMA foreign_keys = ON");
  // Before anything writes to the file: a newer siglab's database is left exactly as it is.
  refuse_if_newer(d.schema_version(), path);
  if (mode == OpenMode::ReadOnly) return d;
  ensure_wal(raw, path);
  // In WAL mode NORMAL survives application crashes; only a power loss can drop the last commits.
  d.exec("PRAGMA synchronous = NORMAL");
  migrate(raw, path);
  return d;
}

Database::Database(Database&& o) noexcept
    : db_(std::exchange(o.db_, nullptr)), path_(std::move(o.path_)) {}

Database& Database::operator=(Database&& o) noexcept {
  if (this != &o) {
    sqlite3_close_v2(db_);
    db_ = std::exchange(o.db_, nullptr);
    path_ = std::move(o.path_);
  }
  return *this;
}

// close_v2: if a statement is still alive the handle closes when it is finalized, instead of
// failing with SQLITE_BUSY and leaking.
Database::~Database() { sqlite3_close_v2(db_); }

int Database::current_schema_version() { return detail::current_schema_version(); }

int Database::schema_version() const { return read_user_version(db_, path_); }

void Database::exec(const std::string& sql) { detail::exec(db_, path_, sql); }

}  // namespace siglab::db
