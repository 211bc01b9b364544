// Runs a sweep's cells on this machine: N worker processes, each `siglab run --manifest M
// --index I --db DIR/cells/KEY.db`, one run per process and one database file per cell. A worker
// that crashes or is killed fails its cell only; the others go on. A rerun skips every cell whose
// file holds a finished run with its key and runs the rest again (failed attempts stay in the
// file, next to the new one). With skip_failed it also skips a cell whose newest attempt failed
// inside its own run (a divergence, a refused config): with the same seed and build it fails the
// same way again. A cell killed from outside (a signal, a stopped sweep) is always run again.
#pragma once

#include <siglab/sweep/sweep_file.hpp>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace siglab::sweep {

struct LocalOptions {
  std::string siglab;                 // the executable each worker runs (the running siglab)
  std::string manifest;               // the cells' manifest, already written
  std::string db_dir;                 // cells/<key>.db and logs/<key>.log below it
  int jobs = 1;                       // worker processes at once
  std::vector<std::string> run_args;  // appended to every `siglab run` (e.g. --plugin-dir D)
  bool skip_failed = false;           // skip cells whose newest attempt failed in its own run
};

struct Progress {
  size_t total = 0, skipped = 0, finished = 0, failed = 0, running = 0;  // skipped: for either reason
  double elapsed_s = 0;
  double eta_s = -1;  // < 0: not known yet (no cell has ended in this session)
};

struct Failure {
  size_t index;
  std::string cell;    // describe(cell)
  std::string reason;  // the run's failure_reason, the signal, or the worker's last output line
};

struct LocalReport {
  size_t total = 0, skipped = 0, finished = 0, failed = 0;
  size_t skipped_failed = 0;  // cells not run because their newest attempt failed in its own run
  bool interrupted = false;  // *stop was set: running workers got SIGTERM, no new ones started
  double cpu_seconds = 0;    // CPU time the workers this call started took (rusage of each)
  std::vector<Failure> failures;
};

std::string cell_db_path(const std::string& db_dir, const std::string& key);
std::string cell_log_path(const std::string& db_dir, const std::string& key);

// Is this cell done? (a finished run with its key in its file)
bool cell_finished(const std::string& db_path, const std::string& key);

// Where a cell stands in its file: never run, finished, its newest attempt failed inside its own
// run, or it was stopped from outside (interrupted, killed by a signal, abandoned by its sweep).
enum class CellState { NotRun, Finished, FailedInRun, Stopped };
CellState cell_state(const std::string& db_path, const std::string& key);

// Runs every cell not yet finished. on_progress is called a few times a second and at every
// change. When *stop becomes true, running workers get SIGTERM and no new ones start.
LocalReport run_local(const std::vector<Cell>& cells, const LocalOptions& options,
                      const std::function<void(const Progress&)>& on_progress,
                      const std::atomic<bool>* stop);

// "sweep 12/40 | 3 skipped, 8 done, 1 failed, 2 running | 0:41 elapsed | ETA 2:10"
std::string progress_line(const Progress& p);

}  // namespace siglab::sweep
