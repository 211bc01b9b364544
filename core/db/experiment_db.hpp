// The SQLite experiment store: open/migrate a database file, and write one run's rows in batched
// transactions. Users query the tables and views in schemas/experiment.sql by name; those names
// (experiments, runs, scalars, events, episodes) are a public contract.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3;

namespace siglab::db {

// Every failure names the database file and what SQLite said.
class DbError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class OpenMode { ReadWrite, ReadOnly };

// One connection. ReadWrite creates the file if needed, sets WAL, foreign keys, busy_timeout and
// synchronous=NORMAL, and migrates the schema to the current version (PRAGMA user_version);
// a file written by a newer schema is refused with a message naming both versions.
// ReadOnly opens with SQLITE_OPEN_READONLY and never migrates.
class Database {
 public:
  static Database open(const std::string& path, OpenMode mode = OpenMode::ReadWrite);
  Database(Database&&) noexcept;
  Database& operator=(Database&&) noexcept;
  ~Database();

  static int current_schema_version();
  int schema_version() const;
  const std::string& path() const { return path_; }
  sqlite3* handle() const { return db_; }
  void exec(const std::string& sql);  // throws DbError naming the file

 private:
  Database(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  sqlite3* db_ = nullptr;
  std::string path_;
};

// What identifies a run; stored in the runs row when the run starts.
struct RunInfo {
  std::string experiment;          // experiments.name (created if new)
  std::string algorithm, env;      // component names
  std::string generator = "none";  // component name or "none"
  uint64_t seed = 0;
  std::string config_json;         // the full resolved config (validated, defaults filled)
  std::string plugins_json;        // [{"kind","name","version","library","file","sha256"}...]
  std::string switch_mode = "never";  // never | fixed | adaptive
  std::string host;                // hostname
  std::string git_revision;        // of the source tree the host was built from
  std::string host_version;        // siglab version
  std::string command_line;
  int64_t total_timesteps = 0;
};

enum class RunStatus { Running, Finished, Failed, Interrupted };
enum class EpisodeKind { Train, Eval, Demo };

// The writer of one run. Rows are buffered in memory and written by flush() in one
// BEGIN IMMEDIATE transaction (the trainer flushes every log period, on every event and at the
// end); each flush also updates the run's heartbeat and env_steps. Not thread-safe: one writer
// per run, used by the trainer thread.
class RunWriter {
 public:
  RunWriter(Database& db, const RunInfo& info);  // inserts the runs row, status 'running'
  ~RunWriter();                                  // flushes what is buffered (never throws)
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  int64_t run_id() const;
  void scalar(int64_t timestep, int64_t env_steps, std::string_view key, double value);  // NaN -> NULL
  void event(int64_t timestep, int64_t env_steps, std::string_view kind, std::string_view payload_json);
  void episode(int64_t timestep, int64_t env_steps, EpisodeKind kind, double ret, int64_t length,
               bool success);
  void timing(int64_t timestep, std::string_view phase, double seconds);  // wall-clock, kept apart
  void flush(int64_t env_steps);
  // Final status; flushes first. reason is stored for failed/interrupted runs.
  void finish(RunStatus status, std::string_view reason, int64_t env_steps);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace siglab::db
