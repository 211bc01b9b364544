// Test helper: runs a query on a database file and returns the rows as strings ("NULL" for NULL).
#pragma once

#include <sqlite3.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace siglab::test {

using Rows = std::vector<std::vector<std::string>>;

// `setup`, when given, runs first on the same connection (statements without results, such as
// the TEMP views of a script whose last statement is `sql`).
inline Rows query(const std::string& db_path, const std::string& sql, const std::string& setup = "") {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    throw std::runtime_error(db_path + ": cannot open");
  }
  char* error = nullptr;
  if (!setup.empty() && sqlite3_exec(db, setup.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "";
    sqlite3_free(error);
    sqlite3_close(db);
    throw std::runtime_error(db_path + ": " + message + " in the setup of: " + sql);
  }
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
    std::string message = sqlite3_errmsg(db);
    sqlite3_close(db);
    throw std::runtime_error(db_path + ": " + message + " in: " + sql);
  }
  Rows rows;
  while (sqlite3_step(stmt) == SQLITE_ROW) {
    auto& row = rows.emplace_back();
    for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
      const auto* text = sqlite3_column_text(stmt, c);
      row.emplace_back(text ? reinterpret_cast<const char*>(text) : "NULL");
    }
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return rows;
}

// Runs statements without results (a test changing a file behind the host's back).
inline void sqlite_exec(const std::string& db_path, const std::string& sql) {
  sqlite3* db = nullptr;
  if (sqlite3_open(db_path.c_str(), &db) != SQLITE_OK) {
    sqlite3_close(db);
    throw std::runtime_error(db_path + ": cannot open");
  }
  char* error = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
  const std::string message = error ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  if (rc != SQLITE_OK) throw std::runtime_error(db_path + ": " + message + " in: " + sql);
}

inline std::string query_one(const std::string& db_path, const std::string& sql) {
  const Rows rows = query(db_path, sql);
  if (rows.empty() || rows[0].empty()) throw std::runtime_error("no row for: " + sql);
  return rows[0][0];
}

}  // namespace siglab::test
