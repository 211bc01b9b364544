// siglab sweep slurm SWEEP --out DIR: the manifest plus a job-array script (DIR/sweep.sbatch)
// whose task I runs cell I on node-local scratch and moves its file to DIR/results/. Cells whose
// result file already holds a finished run are left out of the array, so writing the script
// again after a partial run resubmits only what is missing.
#include "cli_common.hpp"
#include "commands.hpp"
#include "sweep_expand.hpp"

#include <siglab/sweep/local_runner.hpp>
#include <siglab/sweep/manifest.hpp>
#include <siglab/sweep/slurm_script.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace siglab::cli {
namespace {

namespace fs = std::filesystem;

struct Options {
  std::string sweep_file;
  sweep::SlurmOptions slurm;
  std::vector<std::string> plugin_dirs;
};

int write_slurm(Options o) {
  try {
    const auto cells = expand_sweep(o.sweep_file);
    auto& so = o.slurm;
    so.out_dir = fs::absolute(so.out_dir).lexically_normal().string();
    so.siglab = self_executable();
    so.run_args = plugin_dir_args(o.plugin_dirs);
    fs::create_directories(fs::path(so.out_dir) / "results");
    fs::create_directories(fs::path(so.out_dir) / "logs");
    sweep::write_manifest((fs::path(so.out_dir) / "manifest.jsonl").string(), cells);
    std::vector<size_t> todo;
    for (const auto& c : cells)
      if (!sweep::cell_finished(sweep::slurm_result_path(so.out_dir, c.key), c.key)) todo.push_back(c.index);
    if (todo.empty()) {
      std::cout << "all " << cells.size() << " cells have finished results in " << so.out_dir
                << "/results; nothing to submit\n";
      return kExitOk;
    }
    const std::string script = (fs::path(so.out_dir) / "sweep.sbatch").string();
    {
      std::ofstream out(script, std::ios::trunc);
      out << sweep::slurm_script(cells, todo, so);
      if (!out) throw std::runtime_error(script + ": cannot write the job script");
    }
    fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
    std::cout << "wrote " << script << " (" << todo.size() << " of " << cells.size() << " cells)\n"
              << "submit: sbatch " << script << "\n"
              << "then:   siglab merge sweep.db " << so.out_dir << "/results/*.db\n";
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "siglab sweep slurm: " << e.what() << "\n";
    return kExitUsage;
  }
}

}  // namespace

Command add_sweep_slurm(CLI::App& sweep) {
  auto* cmd = sweep.add_subcommand("slurm", "Write a manifest and a Slurm job-array script that runs it");
  auto o = std::make_shared<Options>();
  cmd->add_option("sweep", o->sweep_file, "Sweep file (JSON)")->required();
  cmd->add_option("--out", o->slurm.out_dir, "Shared directory: manifest, script, results/, logs/")->required();
  cmd->add_option("--partition", o->slurm.partition, "Slurm partition (default: the cluster's)");
  cmd->add_option("--time", o->slurm.time, "Time limit per task, e.g. 04:00:00");
  cmd->add_option("--cpus", o->slurm.cpus, "CPUs per task")->capture_default_str();
  cmd->add_option("--max-parallel", o->slurm.max_parallel, "At most this many tasks at once (--array=...%N)");
  cmd->add_option("--job-name", o->slurm.job_name, "Slurm job name")->capture_default_str();
  cmd->add_option("--signal-grace", o->slurm.signal_grace,
                  "SIGTERM this many seconds before the time limit, so the run checkpoints (0: none)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--plugin-dir", o->plugin_dirs, "Also load plugins from this directory or file (repeatable)");
  return {cmd, [o] { return write_slurm(*o); }};
}

}  // namespace siglab::cli
