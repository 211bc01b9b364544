#include <siglab/db/sqlite_stmt.hpp>

#include <sqlite3.h>

#include <cmath>
#include <utility>

namespace siglab::db::detail {

void throw_sqlite(sqlite3* db, const std::string& path, std::string_view what) {
  std::string msg = path + ": " + std::string(what);
  if (db != nullptr) {
    msg += ": ";
    msg += sqlite3_errmsg(db);
    msg += " (code " + std::to_string(sqlite3_extended_errcode(db)) + ")";
  }
  throw DbError(msg, db != nullptr ? sqlite3_errcode(db) & 0xff : 0);
}

void exec(sqlite3* db, const std::string& path, std::string_view sql) {
  char* err = nullptr;
  const std::string text(sql);
  if (const int rc = sqlite3_exec(db, text.c_str(), nullptr, nullptr, &err); rc != SQLITE_OK) {
    const int code = rc & 0xff;
    std::string msg = path + ": " + (err != nullptr ? err : sqlite3_errmsg(db));
    sqlite3_free(err);
    // The start of the statement tells which one failed without flooding the message.
    constexpr size_t kShown = 80;
    msg += " (in: " + text.substr(0, kShown) + (text.size() > kShown ? "...)" : ")");
    throw DbError(msg, code);
  }
}

Stmt::Stmt(sqlite3* db, const std::string& path, std::string_view sql) : db_(db), path_(&path) {
  // PERSISTENT: these statements live as long as the writer, so SQLite keeps them off its
  // short-lived lookaside memory.
  if (sqlite3_prepare_v3(db, sql.data(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT,
                         &stmt_, nullptr) != SQLITE_OK) {
    throw_sqlite(db, path, "cannot prepare \"" + std::string(sql) + "\"");
  }
}

Stmt::Stmt(Stmt&& o) noexcept
    : db_(o.db_), path_(o.path_), stmt_(std::exchange(o.stmt_, nullptr)) {}

Stmt& Stmt::operator=(Stmt&& o) noexcept {
  if (this != &o) {
    sqlite3_finalize(stmt_);
    db_ = o.db_;
    path_ = o.path_;
    stmt_ = std::exchange(o.stmt_, nullptr);
  }
  return *this;
}

Stmt::~Stmt() { sqlite3_finalize(stmt_); }

void Stmt::bind(int i, int64_t v) { sqlite3_bind_int64(stmt_, i, v); }
void Stmt::bind(int i, double v) {
  if (std::isnan(v)) {
    sqlite3_bind_null(stmt_, i);
  } else {
    sqlite3_bind_double(stmt_, i, v);
  }
}
void Stmt::bind(int i, std::string_view v) {
  sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_STATIC);
}
void Stmt::bind_null(int i) { sqlite3_bind_null(stmt_, i); }

bool Stmt::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  // The message is taken before the reset that leaves the statement reusable after the error. It
  // names the statement by its first words only: the user needs what failed and why, not the SQL.
  std::string sql = sqlite3_sql(stmt_) != nullptr ? sqlite3_sql(stmt_) : "";
  if (sql.size() > 32) sql = sql.substr(0, sql.find(' ', 24) == std::string::npos ? 32 : sql.find(' ', 24)) + " ...";
  const std::string msg = *path_ + ": " + sqlite3_errmsg(db_) + " (code " +
                          std::to_string(sqlite3_extended_errcode(db_)) + ", in " + sql + ")";
  sqlite3_reset(stmt_);
  throw DbError(msg, rc & 0xff);
}

void Stmt::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

int64_t Stmt::column_int64(int i) const { return sqlite3_column_int64(stmt_, i); }
double Stmt::column_double(int i) const { return sqlite3_column_double(stmt_, i); }
std::string Stmt::column_text(int i) const {
  const auto* p = sqlite3_column_text(stmt_, i);
  return p != nullptr ? std::string(reinterpret_cast<const char*>(p)) : std::string();
}
bool Stmt::column_is_null(int i) const { return sqlite3_column_type(stmt_, i) == SQLITE_NULL; }

}  // namespace siglab::db::detail

namespace siglab::db {

bool DbError::storage_failure() const {
  switch (sqlite_code_) {
    case SQLITE_FULL:
    case SQLITE_IOERR:
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
    case SQLITE_NOMEM:
    case SQLITE_CORRUPT:
    case SQLITE_CANTOPEN:
      return true;
    default:
      return false;
  }
}

}  // namespace siglab::db
