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

// Every failure names the database file and what SQLite said. sqlite_code: SQLite's primary
// result code where SQLite failed (0 for siglab's own refusals).
class DbError : public std::runtime_error {
 public:
  explicit DbError(const std::string& message, int sqlite_code = 0)
      : std::runtime_error(message), sqlite_code_(sqlite_code) {}
  int sqlite_code() const { return sqlite_code_; }
  // The storage failed (disk full, I/O error, a lock held too long, no memory, a damaged file),
  // as opposed to a refusal of the input.
  bool storage_failure() const;

 private:
  int sqlite_code_;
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
  std::string run_key;             // the sweep cell's stable key (siglab sweep); "" -> NULL
};

enum class RunStatus { Running, Finished, Failed, Interrupted };

// Where one run's rows stood when a checkpoint was taken: the last events, episodes and timings
// row ids written by then, and the last timestep with a complete log period of scalars. Rows past
// them were written after the checkpoint; a resume removes them, and the continuation writes
// them again (run_resume.cpp).
struct RowMarks {
  int64_t event_id = 0, episode_id = 0, timing_rowid = 0;
  int64_t scalars_through = 0;
};
enum class EpisodeKind { Train, Eval, Demo };

// The writer of one run. Rows are buffered in memory and written by flush() in one
// BEGIN IMMEDIATE transaction (the trainer flushes every log period, on every event and at the
// end); each flush also updates the run's heartbeat and env_steps. Not thread-safe: one writer
// per run, used by the trainer thread.
class RunWriter {
 public:
  RunWriter(Database& db, const RunInfo& info);  // inserts the runs row, status 'running'
  // Writes into an existing run (a resume, after resume_run put its row back to 'running').
  RunWriter(Database& db, int64_t run_id);
  ~RunWriter();                                  // flushes what is buffered (never throws)
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  int64_t run_id() const;
  void scalar(int64_t timestep, int64_t env_steps, std::string_view key, double value);  // NaN -> NULL
  void event(int64_t timestep, int64_t env_steps, std::string_view kind, std::string_view payload_json);
  void episode(int64_t timestep, int64_t env_steps, EpisodeKind kind, double ret, int64_t length,
               bool success);
  void timing(int64_t timestep, std::string_view phase, double seconds);  // wall-clock, kept apart
  // A file locked by another writer is not a failure here: the rows stay buffered for the next
  // flush (a warning says so once), until the lock has been held kMaxLockWaitSeconds.
  void flush(int64_t env_steps);
  // Flushes (waiting out a lock as above), then where this run's rows stand (for a checkpoint);
  // scalars_through is left 0.
  RowMarks flush_marks(int64_t env_steps);
  // Final status; flushes first (waiting out a lock). reason is stored for failed/interrupted runs.
  void finish(RunStatus status, std::string_view reason, int64_t env_steps);
  // finish() for the way out of a failure: never throws. When the buffered rows cannot be written
  // (disk full, I/O error) they are dropped and the status alone is written, its reason saying
  // so. Returns "" when everything was written, else what went wrong (and, if even the status
  // could not be written, that too).
  std::string finish_safely(RunStatus status, std::string_view reason, int64_t env_steps) noexcept;

  // How long a flush waits for another connection's write lock before the run fails.
  static constexpr double kMaxLockWaitSeconds = 600.0;
  void set_lock_wait_limit(double seconds);  // tests: a shorter limit than kMaxLockWaitSeconds
  // Leaves the run's row as it is: nothing buffered is written, and destruction does not mark it
  // failed (a resume that was refused before it changed anything).
  void detach();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// What a resume needs from a stored run.
struct StoredRun {
  int64_t run_id = 0;
  std::string status, config_json, plugins_json, run_key;
  int64_t env_steps = 0;
};
// The run's row; DbError naming the file if there is none.
StoredRun stored_run(const Database& db, int64_t run_id);
// The newest run with this sweep key that has not finished, if any (0: none).
int64_t latest_unfinished_run(const Database& db, const std::string& run_key);

// Where a run's rows stand now (what RunWriter::flush_marks reports).
RowMarks row_marks(sqlite3* db, const std::string& path, int64_t run_id);

// Puts a stopped run back to work from a checkpoint, in one transaction: removes the rows written
// after `marks` (resume events excepted: each resume stays on record), sets the row back to
// 'running' (no failure reason, no finish time, env_steps of the checkpoint) and adds an event of
// kind 'resume' at `timestep`. A finished run is refused.
void resume_run(Database& db, int64_t run_id, const RowMarks& marks, int64_t timestep, int64_t env_steps,
                const std::string& payload_json);

}  // namespace siglab::db
