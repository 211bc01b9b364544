// Small helpers shared by the db benchmark programs.
#pragma once

#include <sqlite3.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <siglab/db/experiment_db.hpp>

namespace siglab::db::bench {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// First column of the first row as a double (0 if none).
inline double query_double(sqlite3* db, const std::string& sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
    std::fprintf(stderr, "prepare failed: %s\n  %s\n", sqlite3_errmsg(db), sql.c_str());
    std::exit(1);
  }
  double v = 0;
  if (sqlite3_step(s) == SQLITE_ROW) v = sqlite3_column_double(s, 0);
  sqlite3_finalize(s);
  return v;
}

// Steps through every row, so the time includes computing all of them.
inline long drain(sqlite3* db, const std::string& sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
    std::fprintf(stderr, "prepare failed: %s\n  %s\n", sqlite3_errmsg(db), sql.c_str());
    std::exit(1);
  }
  long n = 0;
  while (sqlite3_step(s) == SQLITE_ROW) ++n;
  sqlite3_finalize(s);
  return n;
}

inline RunInfo bench_info(const std::string& algorithm, const std::string& env,
                          const std::string& generator, const std::string& switch_mode,
                          uint64_t seed) {
  RunInfo info;
  info.experiment = "bench";
  info.algorithm = algorithm;
  info.env = env;
  info.generator = generator;
  info.switch_mode = switch_mode;
  info.seed = seed;
  info.config_json = R"({"bench":true})";
  info.total_timesteps = 250000;
  return info;
}

inline std::string fresh_file(const std::string& dir, const std::string& name) {
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + name;
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  return path;
}

}  // namespace siglab::db::bench
