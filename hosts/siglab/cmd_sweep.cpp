// siglab sweep: a grid of runs from a sweep file. `expand` writes the manifest (one cell per
// line, each with its stable key); `run` (cmd_sweep_run.cpp) runs it with local workers;
// `slurm` (cmd_sweep_slurm.cpp) writes a job array that runs it on a cluster.
#include "cli_common.hpp"
#include "commands.hpp"
#include "sweep_expand.hpp"

#include <siglab/sweep/manifest.hpp>
#include "sweep_estimate.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

namespace siglab::cli {

std::string self_executable() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("siglab") : exe.string();
}

std::vector<std::string> plugin_dir_args(const std::vector<std::string>& dirs) {
  std::vector<std::string> args;
  for (const auto& d : dirs) {
    args.push_back("--plugin-dir");
    args.push_back(std::filesystem::absolute(d).string());
  }
  return args;
}

namespace {

Command add_sweep_expand(CLI::App& sweep) {
  auto* cmd = sweep.add_subcommand("expand", "Expand a sweep file into a manifest (JSON lines, one cell each)");
  struct Options {
    std::string sweep_file, out, costs;
    bool estimate = false;
    std::vector<std::string> plugin_dirs;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("sweep", o->sweep_file, "Sweep file (JSON): base config + axes")->required();
  cmd->add_option("--out", o->out, "Manifest file to write (default: standard output)");
  cmd->add_flag("--estimate", o->estimate,
                "Print each cell's estimated CPU time and the total instead of the manifest (still written with --out)");
  cmd->add_option("--costs", o->costs, "With --estimate: a cost table (JSON) in place of the built-in one");
  cmd->add_option("--plugin-dir", o->plugin_dirs, "With --estimate: also load plugins from here (repeatable)");
  return {cmd, [o] {
            try {
              const auto cells = expand_sweep(o->sweep_file);
              if (!o->out.empty()) {
                refuse_overwrite("--out", o->out, {o->sweep_file});
                sweep::write_manifest(o->out, cells);
                std::cerr << "siglab sweep: " << cells.size() << " cells -> " << o->out << "\n";
              }
              if (o->estimate) {
                const auto costs = o->costs.empty() ? sweep::builtin_costs() : sweep::load_costs(o->costs);
                print_estimate(cells, load_registry(o->plugin_dirs), costs, std::cout);
              } else if (o->out.empty()) {
                for (const auto& c : cells) std::cout << sweep::manifest_line(c) << "\n";
              }
              return kExitOk;
            } catch (const std::exception& e) {
              std::cerr << "siglab sweep expand: " << e.what() << "\n";
              return kExitUsage;
            }
          }};
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "Run a grid of experiments: expand, run locally, or write a Slurm array");
  cmd->require_subcommand(1);
  const std::vector<Command> parts = {add_sweep_expand(*cmd), add_sweep_run(*cmd), add_sweep_slurm(*cmd)};
  return {cmd, [cmd, parts] {
            for (const auto& p : parts)
              if (cmd->got_subcommand(p.command)) return p.run();
            return kExitUsage;
          }};
}

}  // namespace siglab::cli
