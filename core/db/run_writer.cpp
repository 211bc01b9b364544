// RunWriter: one run's rows, buffered in memory and written in one BEGIN IMMEDIATE transaction
// per flush. BEGIN IMMEDIATE takes the write lock up front, so a busy file is waited for
// (busy_timeout) instead of failing mid-transaction the way a read-then-write transaction does.
#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include <siglab/db/experiment_db.hpp>
#include <siglab/db/sqlite_stmt.hpp>

namespace siglab::db {

namespace {

double now_unix_seconds() {
  using namespace std::chrono;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

// A random (version 4) UUID: the key that identifies a run when per-run files are merged, so it
// must not depend on the seed, the host or the clock.
std::string random_uuid() {
  std::random_device rd;  // /dev/urandom (getrandom) in libstdc++ on Linux
  unsigned char b[16];
  for (int i = 0; i < 16; i += 4) {
    const uint32_t r = rd();
    for (int j = 0; j < 4; ++j) b[i + j] = static_cast<unsigned char>(r >> (8 * j));
  }
  b[6] = static_cast<unsigned char>((b[6] & 0x0f) | 0x40);
  b[8] = static_cast<unsigned char>((b[8] & 0x3f) | 0x80);
  char out[37];
  std::snprintf(out, sizeof out,
                "%02x%02x%02x%02x-%02x%02x-%02x%02x-%02x%02x-%02x%02x%02x%02x%02x%02x", b[0], b[1],
                b[2], b[3], b[4], b[5], b[6], b[7], b[8], b[9], b[10], b[11], b[12], b[13], b[14],
                b[15]);
  return out;
}

const char* kind_name(EpisodeKind k) {
  switch (k) {
    case EpisodeKind::Train: return "train";
    case EpisodeKind::Eval: return "eval";
    case EpisodeKind::Demo: return "demo";
  }
  return "train";
}

const char* status_name(RunStatus s) {
  switch (s) {
    case RunStatus::Running: return "running";
    case RunStatus::Finished: return "finished";
    case RunStatus::Failed: return "failed";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "failed";
}

// Lets the key map be searched with a string_view, without building a std::string per point.
struct StringHash {
  using is_transparent = void;
  size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};

}  // namespace

struct RunWriter::Impl {
  struct ScalarRow {
    int64_t timestep, env_steps;
    uint32_t key;  // index into key_names
    double value;
  };
  struct EventRow {
    int64_t timestep, env_steps;
    std::string kind, payload;  // empty payload -> NULL
  };
  struct EpisodeRow {
    int64_t timestep, env_steps;
    EpisodeKind kind;
    double ret;
    int64_t length;
    bool success;
  };
  struct TimingRow {
    int64_t timestep;
    std::string phase;
    double seconds;
  };

  sqlite3* db;
  std::string path;  // the Stmts point at this string; Impl lives on the heap, so it stays put
  int64_t run_id = 0;
  int64_t last_env_steps = 0;
  bool finished = false;
  bool last_write_busy = false;  // the last failed write found the file locked by another writer
  double busy_since = -1.0;      // when writes began to find the lock held (-1: they do not)
  double lock_wait_limit = kMaxLockWaitSeconds;

  // Metric names seen by this writer; key_ids[i] == 0 until a flush has looked it up.
  std::vector<std::string> key_names;
  std::vector<int64_t> key_ids;
  std::unordered_map<std::string, uint32_t, StringHash, std::equal_to<>> key_index;

  std::vector<ScalarRow> scalars;
  std::vector<EventRow> events;
  std::vector<EpisodeRow> episodes;
  std::vector<TimingRow> timings;

  detail::Stmt begin, commit, rollback, key_insert, key_select, scalar_insert, event_insert,
      episode_insert, timing_insert, heartbeat, finish_update;

  Impl(sqlite3* handle, std::string file) : db(handle), path(std::move(file)) {
    begin = detail::Stmt(db, path, "BEGIN IMMEDIATE");
    commit = detail::Stmt(db, path, "COMMIT");
    rollback = detail::Stmt(db, path, "ROLLBACK");
    key_insert = detail::Stmt(db, path, "INSERT INTO metric_keys(name) VALUES (?1) ON CONFLICT DO NOTHING");
    key_select = detail::Stmt(db, path, "SELECT key_id FROM metric_keys WHERE name = ?1");
    // Same (key, timestep) again: the last value wins (a re-logged point is a correction).
    scalar_insert = detail::Stmt(db, path,
        "INSERT INTO scalar_points(run_id, key_id, timestep, env_steps, value) "
        "VALUES (?1, ?2, ?3, ?4, ?5) ON CONFLICT DO UPDATE SET "
        "env_steps = excluded.env_steps, value = excluded.value");
    event_insert = detail::Stmt(db, path,
        "INSERT INTO events(run_id, timestep, env_steps, kind, payload) VALUES (?1, ?2, ?3, ?4, ?5)");
    episode_insert = detail::Stmt(db, path,
        "INSERT INTO episodes(run_id, timestep, env_steps, kind, return, length, success) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
    timing_insert = detail::Stmt(db, path,
        "INSERT INTO timings(run_id, timestep, phase, seconds) VALUES (?1, ?2, ?3, ?4)");
    heartbeat = detail::Stmt(db, path,
        "UPDATE runs SET heartbeat_at = ?2, env_steps = ?3 WHERE run_id = ?1");
    finish_update = detail::Stmt(db, path,
        "UPDATE runs SET status = ?2, failure_reason = ?3, finished_at = ?4 WHERE run_id = ?1");
  }

  // A write that found the file locked. true: give up (the lock has been held too long).
  bool lock_held_too_long() {
    const double now = now_unix_seconds();
    if (busy_since < 0) {
      busy_since = now;
      std::fprintf(stderr, "siglab db: %s is locked by another writer; run %lld keeps its rows in memory and retries\n",
                   path.c_str(), (long long)run_id);
    }
    if (now - busy_since <= lock_wait_limit) return false;
    busy_since = -1.0;  // the failure is reported; a later write waits anew
    return true;
  }

  // write(), retried while another connection holds the lock (each try waits busy_timeout).
  void write_waiting(int64_t env_steps, const RunStatus* final_status, std::string_view reason) {
    for (;;) {
      try {
        write(env_steps, final_status, reason);
        return;
      } catch (const DbError&) {
        if (!last_write_busy || lock_held_too_long()) throw;
      }
    }
  }

  void check_open(const char* what) const {
    if (finished) throw DbError(path + ": run " + std::to_string(run_id) + " is finished; cannot " + what);
  }

  void run(detail::Stmt& s) {
    s.step();
    s.reset();
  }

  // Key ids are looked up inside the transaction, so a key another writer just added is found,
  // and an id from a rolled-back transaction is never kept (see write()).
  void resolve_keys(std::vector<size_t>& resolved_now) {
    for (size_t i = 0; i < key_names.size(); ++i) {
      if (key_ids[i] != 0) continue;
      key_insert.bind(1, std::string_view(key_names[i]));
      run(key_insert);
      key_select.bind(1, std::string_view(key_names[i]));
      key_select.step();
      key_ids[i] = key_select.column_int64(0);
      key_select.reset();
      resolved_now.push_back(i);
    }
  }

  void insert_rows() {
    // In (key, timestep) order the B-tree pages fill sequentially: fewer page splits, a smaller
    // file. stable_sort keeps the last of two same-(key, timestep) points last, so it wins.
    std::stable_sort(scalars.begin(), scalars.end(), [](const ScalarRow& a, const ScalarRow& b) {
      return a.key != b.key ? a.key < b.key : a.timestep < b.timestep;
    });
    for (const auto& r : scalars) {
      scalar_insert.bind(1, run_id);
      scalar_insert.bind(2, key_ids[r.key]);
      scalar_insert.bind(3, r.timestep);
      scalar_insert.bind(4, r.env_steps);
      scalar_insert.bind(5, r.value);
      run(scalar_insert);
    }
    for (const auto& r : events) {
      event_insert.bind(1, run_id);
      event_insert.bind(2, r.timestep);
      event_insert.bind(3, r.env_steps);
      event_insert.bind(4, std::string_view(r.kind));
      if (r.payload.empty()) {
        event_insert.bind_null(5);
      } else {
        event_insert.bind(5, std::string_view(r.payload));
      }
      run(event_insert);
    }
    for (const auto& r : episodes) {
      episode_insert.bind(1, run_id);
      episode_insert.bind(2, r.timestep);
      episode_insert.bind(3, r.env_steps);
      episode_insert.bind(4, std::string_view(kind_name(r.kind)));
      episode_insert.bind(5, r.ret);
      episode_insert.bind(6, r.length);
      episode_insert.bind(7, int64_t{r.success ? 1 : 0});
      run(episode_insert);
    }
    for (const auto& r : timings) {
      timing_insert.bind(1, run_id);
      timing_insert.bind(2, r.timestep);
      timing_insert.bind(3, std::string_view(r.phase));
      timing_insert.bind(4, r.seconds);
      run(timing_insert);
    }
  }

  // One transaction: buffered rows, heartbeat, and (for finish) the final status, so a reader
  // never sees a finished run with rows missing. On failure nothing is kept in the file and the
  // buffer is kept in memory, so a later flush retries it.
  void write(int64_t env_steps, const RunStatus* final_status, std::string_view reason) {
    std::vector<size_t> resolved_now;
    last_write_busy = false;
    try {
      begin.step();
    } catch (...) {
      last_write_busy = (sqlite3_extended_errcode(db) & 0xff) == SQLITE_BUSY;
      throw;
    }
    begin.reset();
    try {
      resolve_keys(resolved_now);
      insert_rows();
      const double now = now_unix_seconds();
      heartbeat.bind(1, run_id);
      heartbeat.bind(2, now);
      heartbeat.bind(3, env_steps);
      run(heartbeat);
      if (final_status != nullptr) {
        finish_update.bind(1, run_id);
        finish_update.bind(2, std::string_view(status_name(*final_status)));
        if (*final_status == RunStatus::Finished) {
          finish_update.bind_null(3);
        } else {
          finish_update.bind(3, reason);
        }
        finish_update.bind(4, now);
        run(finish_update);
      }
      run(commit);
    } catch (...) {
      last_write_busy = (sqlite3_extended_errcode(db) & 0xff) == SQLITE_BUSY;
      sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
      for (size_t i : resolved_now) key_ids[i] = 0;
      throw;
    }
    busy_since = -1.0;
    last_env_steps = env_steps;
    scalars.clear();
    events.clear();
    episodes.clear();
    timings.clear();
    if (final_status != nullptr) finished = true;
  }
};

RunWriter::RunWriter(Database& db, const RunInfo& info)
    : impl_(std::make_unique<Impl>(db.handle(), db.path())) {
  Impl& m = *impl_;
  if (info.experiment.empty()) throw DbError(m.path + ": RunInfo.experiment is empty");
  if (info.switch_mode != "never" && info.switch_mode != "fixed" && info.switch_mode != "adaptive") {
    throw DbError(m.path + ": switch_mode '" + info.switch_mode + "' is not never|fixed|adaptive");
  }
  // Empty means "not given"; anything else must be JSON, checked here so the message says which.
  const std::string config = info.config_json.empty() ? "{}" : info.config_json;
  const std::string plugins = info.plugins_json.empty() ? "[]" : info.plugins_json;
  if (!nlohmann::json::accept(config)) throw DbError(m.path + ": RunInfo.config_json is not valid JSON");
  if (!nlohmann::json::accept(plugins)) throw DbError(m.path + ": RunInfo.plugins_json is not valid JSON");

  detail::Stmt exp_insert(m.db, m.path, "INSERT INTO experiments(name) VALUES (?1) ON CONFLICT DO NOTHING");
  detail::Stmt exp_select(m.db, m.path, "SELECT experiment_id FROM experiments WHERE name = ?1");
  detail::Stmt run_insert(m.db, m.path,
      "INSERT INTO runs(run_uuid, experiment_id, algorithm, env, generator, seed, config_json, "
      "plugins, host, git_revision, host_version, command_line, switch_mode, status, started_at, "
      "heartbeat_at, env_steps, total_timesteps, run_key) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, 'running', ?14, ?14, 0, ?15, ?16)");
  const std::string uuid = random_uuid();
  const std::string generator = info.generator.empty() ? "none" : info.generator;
  m.begin.step();
  m.begin.reset();
  try {
    exp_insert.bind(1, std::string_view(info.experiment));
    exp_insert.step();
    exp_select.bind(1, std::string_view(info.experiment));
    exp_select.step();
    const int64_t experiment_id = exp_select.column_int64(0);
    exp_select.reset();
    run_insert.bind(1, std::string_view(uuid));
    run_insert.bind(2, experiment_id);
    run_insert.bind(3, std::string_view(info.algorithm));
    run_insert.bind(4, std::string_view(info.env));
    run_insert.bind(5, std::string_view(generator));
    // SQLite integers are signed 64-bit: seeds above 2^63 are stored as their two's complement.
    run_insert.bind(6, static_cast<int64_t>(info.seed));
    run_insert.bind(7, std::string_view(config));
    run_insert.bind(8, std::string_view(plugins));
    run_insert.bind(9, std::string_view(info.host));
    run_insert.bind(10, std::string_view(info.git_revision));
    run_insert.bind(11, std::string_view(info.host_version));
    run_insert.bind(12, std::string_view(info.command_line));
    run_insert.bind(13, std::string_view(info.switch_mode));
    run_insert.bind(14, now_unix_seconds());
    run_insert.bind(15, info.total_timesteps);
    if (info.run_key.empty()) {
      run_insert.bind_null(16);
    } else {
      run_insert.bind(16, std::string_view(info.run_key));
    }
    run_insert.step();
    m.run_id = sqlite3_last_insert_rowid(m.db);
    m.run(m.commit);
  } catch (...) {
    sqlite3_exec(m.db, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

RunWriter::RunWriter(Database& db, int64_t run_id) : impl_(std::make_unique<Impl>(db.handle(), db.path())) {
  const StoredRun stored = stored_run(db, run_id);
  if (stored.status == "finished") throw DbError(db.path() + ": run " + std::to_string(run_id) + " has finished");
  impl_->run_id = run_id;
  impl_->last_env_steps = stored.env_steps;
}

// A writer destroyed without finish() means the trainer left by an exception (or forgot): the
// run is marked failed so it does not sit as 'running' until its heartbeat goes stale.
RunWriter::~RunWriter() {
  if (!impl_ || impl_->finished) return;
  try {
    const char* why = std::uncaught_exceptions() > 0
                          ? "RunWriter destroyed during exception unwinding, before finish()"
                          : "RunWriter destroyed before finish()";
    const RunStatus failed = RunStatus::Failed;
    impl_->write(impl_->last_env_steps, &failed, why);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "siglab db: %s\n", e.what());  // destructors must not throw
  } catch (...) {
  }
}

int64_t RunWriter::run_id() const { return impl_->run_id; }

void RunWriter::scalar(int64_t timestep, int64_t env_steps, std::string_view key, double value) {
  Impl& m = *impl_;
  m.check_open("log a scalar");
  auto it = m.key_index.find(key);
  uint32_t k;
  if (it == m.key_index.end()) {
    k = static_cast<uint32_t>(m.key_names.size());
    m.key_names.emplace_back(key);
    m.key_ids.push_back(0);
    m.key_index.emplace(std::string(key), k);
  } else {
    k = it->second;
  }
  m.scalars.push_back({timestep, env_steps, k, value});
  m.last_env_steps = std::max(m.last_env_steps, env_steps);
}

void RunWriter::event(int64_t timestep, int64_t env_steps, std::string_view kind,
                      std::string_view payload_json) {
  Impl& m = *impl_;
  m.check_open("log an event");
  // Checked now, not at flush: one bad payload must not make the whole batch fail.
  if (!payload_json.empty() && !nlohmann::json::accept(payload_json)) {
    throw DbError(m.path + ": event '" + std::string(kind) + "' payload is not valid JSON");
  }
  m.events.push_back({timestep, env_steps, std::string(kind), std::string(payload_json)});
  m.last_env_steps = std::max(m.last_env_steps, env_steps);
}

void RunWriter::episode(int64_t timestep, int64_t env_steps, EpisodeKind kind, double ret,
                        int64_t length, bool success) {
  Impl& m = *impl_;
  m.check_open("log an episode");
  m.episodes.push_back({timestep, env_steps, kind, ret, length, success});
  m.last_env_steps = std::max(m.last_env_steps, env_steps);
}

void RunWriter::timing(int64_t timestep, std::string_view phase, double seconds) {
  Impl& m = *impl_;
  m.check_open("log a timing");
  m.timings.push_back({timestep, std::string(phase), seconds});
}

void RunWriter::flush(int64_t env_steps) {
  Impl& m = *impl_;
  m.check_open("flush");
  try {
    m.write(env_steps, nullptr, {});
  } catch (const DbError&) {
    if (!m.last_write_busy || m.lock_held_too_long()) throw;
    // Locked: the rows stay buffered and the next flush writes them.
  }
}

void RunWriter::set_lock_wait_limit(double seconds) { impl_->lock_wait_limit = seconds; }

void RunWriter::detach() { impl_->finished = true; }

RowMarks RunWriter::flush_marks(int64_t env_steps) {
  impl_->check_open("flush");
  impl_->write_waiting(env_steps, nullptr, {});
  return row_marks(impl_->db, impl_->path, impl_->run_id);
}

void RunWriter::finish(RunStatus status, std::string_view reason, int64_t env_steps) {
  impl_->check_open("finish it again");
  if (status == RunStatus::Running) {
    throw DbError(impl_->path + ": finish() needs a final status, not Running");
  }
  impl_->write_waiting(env_steps, &status, reason);
}

std::string RunWriter::finish_safely(RunStatus status, std::string_view reason, int64_t env_steps) noexcept {
  Impl& m = *impl_;
  if (m.finished) return {};
  std::string error;
  try {
    finish(status, reason, env_steps);
    return {};
  } catch (const std::exception& e) {
    error = e.what();
  }
  // The rows cannot be written; the status is small and may still fit (a full disk often has a
  // page or two left in the WAL), so the run does not sit as 'running' without a reason.
  try {
    m.scalars.clear();
    m.events.clear();
    m.episodes.clear();
    m.timings.clear();
    const std::string why = std::string(reason) + (reason.empty() ? "" : "; ") +
                            "rows after the last successful write were lost: " + error;
    const RunStatus recorded = status == RunStatus::Finished ? RunStatus::Failed : status;
    m.write(std::max(env_steps, m.last_env_steps), &recorded, why);
  } catch (const std::exception& e) {
    error += "; the run's status could not be written either: " + std::string(e.what());
  }
  m.finished = true;  // nothing more to try: the destructor must not
  return error;
}

}  // namespace siglab::db
