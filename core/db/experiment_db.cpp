// Database: open a file with siglab's connection settings and bring its schema up to date.
#include <siglab/db/experiment_db.hpp>

#include <sqlite3.h>

#include <chrono>
#include <thread>
#include <utility>

#include <siglab/db/migrations.hpp>
#include <siglab/db/sqlite_stmt.hpp>

namespace siglab::db {

namespace {

// Waiting beats failing: another run's writer holds the lock for one short batch at a time.
constexpr int kBusyTimeoutMs = 10000;

int read_user_version(sqlite3* db, const std::string& path) {
  // The first read of the file: a file that is not SQLite at all is named as such here.
  try {
    detail::Stmt s(db, path, "PRAGMA user_version");
    s.step();
    return static_cast<int>(s.column_int64(0));
  } catch (const DbError& e) {
    if (e.sqlite_code() == SQLITE_NOTADB) throw DbError(path + ": not an SQLite database (so not a siglab one)", SQLITE_NOTADB);
    throw;
  }
}

// A file with tables but no siglab schema version is somebody else's database: it is refused
// before anything (WAL mode, -wal/-shm files) touches it. A read-only open also refuses an empty
// file, since there is nothing of siglab's to read in it.
// The version is read again with the tables, in one statement and so from one snapshot: read
// apart, another process's migration could commit between the two reads, and its tables would
// be seen beside the version 0 read before them (eight processes opening one new file at once).
void refuse_foreign(sqlite3* db, const std::string& path, int version, OpenMode mode) {
  if (version != 0) return;
  detail::Stmt n(db, path,
                 "SELECT (SELECT user_version FROM pragma_user_version), "
                 "count(*) FROM sqlite_schema WHERE name NOT LIKE 'sqlite_%'");
  n.step();
  if (n.column_int64(0) != 0) return;  // siglab's schema, committed since `version` was read
  if (n.column_int64(1) != 0) throw DbError(path + ": not a siglab database (it has tables but no siglab schema version)");
  if (mode == OpenMode::ReadOnly) throw DbError(path + ": not a siglab database (it is empty)");
}

void refuse_if_newer(int version, const std::string& path) {
  if (version > detail::current_schema_version()) {
    throw DbError(path + ": database schema version " + std::to_string(version) +
                  " is newer than this siglab (" +
                  std::to_string(detail::current_schema_version()) + "); upgrade siglab");
  }
}

// The journal mode ("wal", "delete", ...), or "" when the file is busy.
std::string try_journal_mode(sqlite3* db, const std::string& path, const char* sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) {
    detail::throw_sqlite(db, path, std::string("cannot prepare ") + sql);
  }
  const int rc = sqlite3_step(s);
  std::string mode;
  if (rc == SQLITE_ROW) {
    const auto* t = sqlite3_column_text(s, 0);
    mode = t != nullptr ? reinterpret_cast<const char*>(t) : "";
  }
  sqlite3_finalize(s);
  if (rc == SQLITE_ROW) return mode;
  if (rc == SQLITE_BUSY || rc == SQLITE_LOCKED) return "";
  detail::throw_sqlite(db, path, std::string("\"") + sql + "\" failed");
}

// WAL is a property of the file: set it once, and only check it on later opens. Switching needs
// a moment of exclusive access, and SQLite answers SQLITE_BUSY there without calling the busy
// handler (seen when 8 connections open one new file at once), so we wait ourselves, checking
// whether another connection made the switch meanwhile.
void ensure_wal(sqlite3* db, const std::string& path) {
  using namespace std::chrono;
  const auto deadline = steady_clock::now() + milliseconds(kBusyTimeoutMs);
  for (;;) {
    if (try_journal_mode(db, path, "PRAGMA journal_mode") == "wal") return;
    const std::string mode = try_journal_mode(db, path, "PRAGMA journal_mode=WAL");
    if (mode == "wal" || mode == "memory") return;  // in-memory databases cannot be WAL
    if (!mode.empty()) {
      throw DbError(path + ": cannot switch to WAL journal mode (got '" + mode +
                    "'); is the file on a network filesystem?");
    }
    if (steady_clock::now() > deadline) {
      throw DbError(path + ": cannot switch to WAL journal mode: database is locked");
    }
    std::this_thread::sleep_for(milliseconds(5));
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
    refuse_foreign(db, path, version, OpenMode::ReadWrite);  // again, now under the write lock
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
  // SQLite would take "" as a private temporary database and lose everything at exit.
  if (path.empty()) throw DbError("the database path is empty: give a file, e.g. --db runs.db");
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
  sqlite3_busy_timeout(raw, kBusyTimeoutMs);
  d.exec("PRAGMA foreign_keys = ON");
  // Before anything writes to the file: a newer siglab's database, or somebody else's, is left
  // exactly as it is.
  const int version = d.schema_version();
  refuse_if_newer(version, path);
  refuse_foreign(raw, path, version, mode);
  if (mode == OpenMode::ReadOnly) return d;
  if (sqlite3_db_readonly(raw, "main") == 1)
    throw DbError(path + ": the file is read-only (see its permissions); siglab must write to it");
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
