#include <siglab/sweep/local_runner.hpp>

#include <siglab/db/experiment_db.hpp>
#include <siglab/db/run_keys.hpp>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

namespace siglab::sweep {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The reasons this file writes into a run row closed from outside its process (see
// failure_reason and run_local): such a cell did not fail on its own and is always run again.
constexpr const char* kKilledReason = "worker killed by signal ";
constexpr const char* kAbandonedReason = "abandoned: its sweep stopped before the run ended";

struct Worker {
  const Cell* cell;
  std::string db_path;
};

// The last non-empty line a worker wrote (its error message, when it failed before a run row).
std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty() && line.find_first_not_of(" \r\t") != std::string::npos) last = line;
  return last.empty() ? "no output" : last;
}

// fork + exec of one worker, its output appended to the cell's log. Everything the child needs
// is built before fork: between fork and exec only async-signal-safe calls are allowed.
pid_t launch(const LocalOptions& o, const Cell& cell, const std::string& db_path, const std::string& log) {
  std::vector<std::string> args = {o.siglab, "run", "--manifest", o.manifest, "--index",
                                   std::to_string(cell.index), "--db", db_path, "--quiet"};
  args.insert(args.end(), o.run_args.begin(), o.run_args.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid != 0) return pid;  // parent (or -1)
  // If the sweep dies (even by SIGKILL), its workers get SIGTERM and record their runs as
  // interrupted, instead of running on unseen beside the next sweep's retry of their cells.
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(130);  // the sweep died before prctl took effect
  const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  const int in = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (out >= 0) {
    dup2(out, STDOUT_FILENO);
    dup2(out, STDERR_FILENO);
  }
  if (in >= 0) dup2(in, STDIN_FILENO);
  execv(argv[0], argv.data());
  _exit(127);
}

// Why a worker's cell failed, from what it left: the run row's reason, else its last output.
std::string failure_reason(int status, const Worker& w, const std::string& log) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const std::string why = kKilledReason + std::to_string(sig) + " (" + strsignal(sig) + ")";
    // Its run row (if it got that far) still says running: nothing inside the process could
    // change it. Close it here, so the file tells the truth on its own.
    std::error_code ec;
    if (fs::exists(w.db_path, ec)) {
      try {
        auto db = db::Database::open(w.db_path);
        db::fail_running_runs(db, w.cell->key, why);
      } catch (const std::exception&) {
        // The reason is still reported by the sweep; the row then shows as stale.
      }
    }
    return why;
  }
  const int code = WEXITSTATUS(status);
  if (code == 127) return "could not start the worker (exec failed)";
  try {
    std::error_code ec;
    if (fs::exists(w.db_path, ec)) {
      const auto db = db::Database::open(w.db_path, db::OpenMode::ReadOnly);
      const auto runs = db::cell_runs(db, w.cell->key);
      if (!runs.latest_reason.empty() && runs.latest_status != "finished")
        return runs.latest_reason + " (exit " + std::to_string(code) + ")";
    }
  } catch (const std::exception&) {
  }
  return last_line(log) + " (exit " + std::to_string(code) + ")";
}

}  // namespace

std::string cell_db_path(const std::string& db_dir, const std::string& key) {
  return (fs::path(db_dir) / "cells" / (key + ".db")).string();
}

std::string cell_log_path(const std::string& db_dir, const std::string& key) {
  return (fs::path(db_dir) / "logs" / (key + ".log")).string();
}

bool cell_finished(const std::string& db_path, const std::string& key) {
  return cell_state(db_path, key) == CellState::Finished;
}

CellState cell_state(const std::string& db_path, const std::string& key) {
  std::error_code ec;
  if (!fs::exists(db_path, ec)) return CellState::NotRun;
  db::CellRuns runs;
  try {
    const auto db = db::Database::open(db_path, db::OpenMode::ReadOnly);
    runs = db::cell_runs(db, key);
  } catch (const std::exception&) {
    return CellState::NotRun;  // unreadable or foreign: run the cell again (into the same file, which fails loudly)
  }
  if (runs.finished) return CellState::Finished;
  if (runs.attempts == 0) return CellState::NotRun;
  const auto& why = runs.latest_reason;
  const bool from_outside = why.starts_with(kKilledReason) || why.starts_with(kAbandonedReason);
  // 'running' here is a run whose process is gone (only one sweep works in a directory at a time).
  return runs.latest_status == "failed" && !from_outside ? CellState::FailedInRun : CellState::Stopped;
}

LocalReport run_local(const std::vector<Cell>& cells, const LocalOptions& o,
                      const std::function<void(const Progress&)>& on_progress,
                      const std::atomic<bool>* stop) {
  fs::create_directories(fs::path(o.db_dir) / "cells");
  fs::create_directories(fs::path(o.db_dir) / "logs");
  LocalReport report;
  report.total = cells.size();
  std::deque<const Cell*> pending;
  for (const auto& c : cells) {
    const std::string path = cell_db_path(o.db_dir, c.key);
    const CellState state = cell_state(path, c.key);
    if (state == CellState::Finished) {
      ++report.skipped;
      continue;
    }
    if (state == CellState::FailedInRun && o.skip_failed) {
      ++report.skipped_failed;
      continue;
    }
    if (state == CellState::Stopped) {
      // A run still 'running' here belongs to a sweep that was stopped or killed: only one sweep
      // works in a directory at a time, so its process is gone.
      try {
        auto db = db::Database::open(path);
        db::fail_running_runs(db, c.key, kAbandonedReason);
      } catch (const std::exception&) {
      }
    }
    pending.push_back(&c);
  }

  const auto start = Clock::now();
  std::map<pid_t, Worker> running;
  bool stopping = false;
  auto progress = [&] {
    Progress p;
    p.total = report.total;
    p.skipped = report.skipped + report.skipped_failed;
    p.finished = report.finished;
    p.failed = report.failed;
    p.running = running.size();
    p.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
    const size_t ended = report.finished + report.failed;
    if (ended > 0) p.eta_s = p.elapsed_s / double(ended) * double(pending.size() + running.size());
    if (on_progress) on_progress(p);
  };
  auto last_progress = Clock::now();
  progress();

  while (!pending.empty() || !running.empty()) {
    if (stop != nullptr && stop->load() && !stopping) {
      stopping = true;
      report.interrupted = true;
      pending.clear();
      for (const auto& [pid, w] : running) kill(pid, SIGTERM);
    }
    while (!stopping && running.size() < size_t(std::max(1, o.jobs)) && !pending.empty()) {
      const Cell* c = pending.front();
      pending.pop_front();
      Worker w{c, cell_db_path(o.db_dir, c->key)};
      const pid_t pid = launch(o, *c, w.db_path, cell_log_path(o.db_dir, c->key));
      if (pid < 0) {
        ++report.failed;
        report.failures.push_back({c->index, describe(*c), std::string("fork failed: ") + strerror(errno)});
        continue;
      }
      running.emplace(pid, std::move(w));
      progress();
    }
    int status = 0;
    rusage usage{};
    const pid_t pid = wait4(-1, &status, WNOHANG, &usage);
    if (pid > 0) {
      const auto it = running.find(pid);
      if (it == running.end()) continue;  // not one of ours
      const Worker w = it->second;
      running.erase(it);
      // The worker's CPU time (user + system, its own children included), whatever its outcome.
      report.cpu_seconds += double(usage.ru_utime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec) +
                            double(usage.ru_stime.tv_sec) + 1e-6 * double(usage.ru_stime.tv_usec);
      if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        ++report.finished;
      } else if (!(stopping && WIFEXITED(status) && WEXITSTATUS(status) == 130)) {
        // A worker interrupted because the sweep stopped is neither done nor failed: the next
        // sweep runs it again. Anything else is the cell's failure.
        ++report.failed;
        report.failures.push_back(
            {w.cell->index, describe(*w.cell), failure_reason(status, w, cell_log_path(o.db_dir, w.cell->key))});
      }
      progress();
      last_progress = Clock::now();
      continue;
    }
    if (pid < 0 && errno == ECHILD) {  // someone else reaped our workers: nothing to wait for
      for (const auto& [lost, w] : running) {
        ++report.failed;
        report.failures.push_back({w.cell->index, describe(*w.cell), "worker lost (reaped elsewhere)"});
      }
      running.clear();
      continue;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (Clock::now() - last_progress > std::chrono::milliseconds(250)) {
      progress();
      last_progress = Clock::now();
    }
  }
  return report;
}

std::string progress_line(const Progress& p) {
  auto clock = [](double s) {
    const long t = long(s + 0.5);
    char b[32];
    if (t >= 3600) std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
    else std::snprintf(b, sizeof b, "%ld:%02ld", t / 60, t % 60);
    return std::string(b);
  };
  const size_t ended = p.skipped + p.finished + p.failed;
  std::string line = "sweep " + std::to_string(ended) + "/" + std::to_string(p.total) + " | ";
  if (p.skipped > 0) line += std::to_string(p.skipped) + " skipped, ";
  line += std::to_string(p.finished) + " done, " + std::to_string(p.failed) + " failed, " +
          std::to_string(p.running) + " running | " + clock(p.elapsed_s) + " elapsed";
  line += p.eta_s >= 0 ? " | ETA " + clock(p.eta_s) : " | ETA --";
  return line;
}

}  // namespace siglab::sweep
