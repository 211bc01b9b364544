// Shared helpers for the db tests: a scratch directory and one-line SQL queries.
#pragma once

#include <sqlite3.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <siglab/db/experiment_db.hpp>

namespace siglab::db::test {

// A fresh directory per test case, removed afterwards.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    dir_ = std::filesystem::temp_directory_path() /
           ("siglab_db_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

// Every row of a query, each column as text; NULL reads as "NULL".
inline std::vector<std::vector<std::string>> rows(sqlite3* db, const std::string& sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
    throw std::runtime_error("prepare failed: " + std::string(sqlite3_errmsg(db)) + " in " + sql);
  }
  std::vector<std::vector<std::string>> out;
  int rc;
  while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
    std::vector<std::string> row;
    for (int i = 0; i < sqlite3_column_count(s); ++i) {
      const auto* t = sqlite3_column_text(s, i);
      row.emplace_back(t != nullptr ? reinterpret_cast<const char*>(t) : "NULL");
    }
    out.push_back(std::move(row));
  }
  sqlite3_finalize(s);
  if (rc != SQLITE_DONE) throw std::runtime_error("step failed: " + std::string(sqlite3_errmsg(db)));
  return out;
}
inline std::vector<std::vector<std::string>> rows(const Database& db, const std::string& sql) {
  return rows(db.handle(), sql);
}

// The first column of the first row (the query must return one).
inline std::string text(const Database& db, const std::string& sql) {
  auto r = rows(db, sql);
  if (r.empty()) throw std::runtime_error("no row from " + sql);
  return r[0][0];
}
inline double real(const Database& db, const std::string& sql) { return std::stod(text(db, sql)); }
inline long long integer(const Database& db, const std::string& sql) {
  return std::stoll(text(db, sql));
}

inline RunInfo sample_info(const std::string& experiment = "exp") {
  RunInfo info;
  info.experiment = experiment;
  info.algorithm = "sac";
  info.env = "lift";
  info.seed = 7;
  info.config_json = R"({"algorithm":{"name":"sac"},"seed":7})";
  info.plugins_json = R"([{"kind":"algorithm","name":"sac","version":"0.1.0"}])";
  info.host = "testhost";
  info.git_revision = "abc123";
  info.host_version = "0.1.0";
  info.command_line = "siglab run quickstart";
  info.total_timesteps = 1000;
  return info;
}

}  // namespace siglab::db::test
