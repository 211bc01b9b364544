// Internal RAII helpers over the SQLite C API; every error they throw names the database file.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <siglab/db/experiment_db.hpp>

struct sqlite3_stmt;

namespace siglab::db::detail {

// "FILE: what: sqlite message (extended code)".
[[noreturn]] void throw_sqlite(sqlite3* db, const std::string& path, std::string_view what);

// sqlite3_exec for statements without results; throws DbError naming path.
void exec(sqlite3* db, const std::string& path, std::string_view sql);

// One prepared statement, reused across many steps (reset() between them).
class Stmt {
 public:
  Stmt() = default;
  Stmt(sqlite3* db, const std::string& path, std::string_view sql);
  Stmt(Stmt&& o) noexcept;
  Stmt& operator=(Stmt&& o) noexcept;
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  ~Stmt();

  // Parameters are 1-based, as in SQLite. Text is bound SQLITE_STATIC: it must outlive step().
  void bind(int i, int64_t v);
  void bind(int i, double v);  // NaN -> NULL explicitly, whatever the SQLite build does
  void bind(int i, std::string_view v);
  void bind_null(int i);
  bool step();  // true: a row is ready; false: done. Throws on error.
  void reset();  // ready for new bindings; errors were already reported by step()
  int64_t column_int64(int i) const;
  double column_double(int i) const;
  std::string column_text(int i) const;
  bool column_is_null(int i) const;

 private:
  sqlite3* db_ = nullptr;
  const std::string* path_ = nullptr;  // owned by the Database / RunWriter that owns this Stmt
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace siglab::db::detail
