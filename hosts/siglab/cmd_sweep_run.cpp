// siglab sweep run SWEEP --jobs N: every cell in its own worker process and database file under
// --db-dir, progress on a terminal, a summary of what failed and why; --merge gathers the files.
#include "cli_common.hpp"
#include "commands.hpp"
#include "sweep_expand.hpp"

#include <siglab/sweep/cost_estimate.hpp>
#include <siglab/sweep/local_runner.hpp>
#include <siglab/sweep/manifest.hpp>

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace siglab::cli {
namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop.store(true); }

struct Options {
  std::string sweep_file, db_dir, merge;
  int jobs = 1;
  std::vector<std::string> plugin_dirs;
  bool quiet = false;
  bool skip_failed = false;
};

// Rewrites one line on a terminal; elsewhere (a log file) prints a line whenever a cell ends.
class SweepProgress {
 public:
  explicit SweepProgress(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO) == 1) {}
  void update(const sweep::Progress& p) {
    if (quiet_) return;
    const size_t ended = p.finished + p.failed;
    if (tty_) {
      std::fprintf(stderr, "\r\033[K%s", sweep::progress_line(p).c_str());
      printed_ = true;
    } else if (ended != last_ended_) {
      std::fprintf(stderr, "%s\n", sweep::progress_line(p).c_str());
    }
    last_ended_ = ended;
  }
  void finish() {
    if (printed_) std::fprintf(stderr, "\n");
    printed_ = false;
  }

 private:
  bool quiet_, tty_;
  bool printed_ = false;
  size_t last_ended_ = 0;
};

int run_sweep(const Options& o) {
  std::vector<sweep::Cell> cells;
  sweep::LocalOptions lo;
  try {
    if (o.jobs < 1) throw std::invalid_argument("--jobs must be at least 1");
    cells = expand_sweep(o.sweep_file);
    lo.db_dir = o.db_dir.empty() ? fs::path(o.sweep_file).stem().string() + "-results" : o.db_dir;
    fs::create_directories(lo.db_dir);
    lo.manifest = (fs::path(lo.db_dir) / "manifest.jsonl").string();
    sweep::write_manifest(lo.manifest, cells);
  } catch (const std::exception& e) {
    std::cerr << "siglab sweep run: " << e.what() << "\n";
    return kExitUsage;
  }
  lo.siglab = self_executable();
  lo.jobs = o.jobs;
  lo.run_args = plugin_dir_args(o.plugin_dirs);
  lo.skip_failed = o.skip_failed;

  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  if (!o.quiet)
    std::cerr << "siglab sweep: " << cells.size() << " cells, " << o.jobs << " worker(s), files in " << lo.db_dir
              << "\n";
  SweepProgress progress(o.quiet);
  const auto report = sweep::run_local(cells, lo, [&](const sweep::Progress& p) { progress.update(p); }, &g_stop);
  progress.finish();

  for (const auto& f : report.failures)
    std::cerr << "failed: cell " << f.index << " (" << f.cell << "): " << f.reason << "\n";
  if (!o.quiet) {
    const std::string failed_before =
        report.skipped_failed > 0 ? ", " + std::to_string(report.skipped_failed) + " skipped (failed before)" : "";
    std::printf("sweep: %zu cells: %zu finished now, %zu skipped (finished before)%s, %zu failed%s\n", report.total,
                report.finished, report.skipped, failed_before.c_str(), report.failed,
                report.interrupted ? ", interrupted (rerun to continue)" : "");
    std::printf("cpu: %s taken by this sweep's workers (%.4f CPU h; cells skipped as finished before not counted)\n",
                sweep::format_cpu_time(report.cpu_seconds).c_str(), report.cpu_seconds / 3600);
    if (!report.failures.empty())
      std::printf("logs: %s/logs/<key>.log; rerun the same command to retry the failed cells\n", lo.db_dir.c_str());
    if (report.skipped_failed > 0)
      std::printf("without --skip-failed a rerun retries the %zu cell(s) that failed before\n", report.skipped_failed);
  }
  // A cell left alone as failed is still not done: the sweep did not succeed.
  const bool any_failed = report.failed > 0 || report.skipped_failed > 0;
  int rc = report.interrupted ? kExitInterrupted : any_failed ? kExitRunFailed : kExitOk;
  if (!o.merge.empty() && !report.interrupted) {
    std::vector<std::string> files;
    for (const auto& c : cells) {
      const std::string f = sweep::cell_db_path(lo.db_dir, c.key);
      if (fs::exists(f)) files.push_back(f);
    }
    const int merged = merge_into(o.merge, files, o.quiet);
    if (merged != kExitOk) rc = merged;
  }
  return rc;
}

}  // namespace

Command add_sweep_run(CLI::App& sweep) {
  auto* cmd = sweep.add_subcommand("run", "Run a sweep's cells in local worker processes, one database file each");
  auto o = std::make_shared<Options>();
  cmd->add_option("sweep", o->sweep_file, "Sweep file (JSON)")->required();
  cmd->add_option("--jobs,-j", o->jobs, "Worker processes at once")->capture_default_str();
  cmd->add_option("--db-dir", o->db_dir, "Directory of the per-cell files (default: <sweep name>-results)");
  cmd->add_option("--merge", o->merge, "Afterwards, merge every cell's file into this database");
  cmd->add_option("--plugin-dir", o->plugin_dirs, "Also load plugins from this directory or file (repeatable)");
  cmd->add_flag("--quiet", o->quiet, "No progress or summary (failures are still listed)");
  cmd->add_flag("--skip-failed", o->skip_failed,
                "Leave alone the cells whose newest attempt failed in its own run (a divergence, a refused "
                "config): it fails the same way again. Cells killed or stopped from outside still run");
  return {cmd, [o] { return run_sweep(*o); }};
}

}  // namespace siglab::cli
