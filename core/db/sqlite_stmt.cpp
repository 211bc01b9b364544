#include "db/sqlite_stmt.hpp"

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
  throw DbError(msg);
}

void exec(sqlite3* db, const std::string& path, std::string_view sql) {
  char* err = nullptr;
  const std::string text(sql);
  if (sqlite3_exec(db, text.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = path + ": " + (err != nullptr ? err : sqlite3_errmsg(db));
    sqlite3_free(err);
    // The start of the statement tells which one failed without flooding the message.
    constexpr size_t kShown = 80;
    msg += " (in: " + text.substr(0, kShown) + (text.size() > kShown ? "...)" : ")");
    throw DbError(msg);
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
  const char* sql = sqlite3_sql(stmt_);
  // The message is taken before the reset that leaves the statement reusable after the error.
  const std::string msg = *path_ + ": \"" + (sql != nullptr ? sql : "") + "\" failed: " +
                          sqlite3_errmsg(db_) + " (code " +
                          std::to_string(sqlite3_extended_errcode(db_)) + ")";
  sqlite3_reset(stmt_);
  throw DbError(msg);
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
