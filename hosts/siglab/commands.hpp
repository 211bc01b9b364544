// The subcommands. Each add_* declares its options on the app and returns how to run it.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace siglab::cli {

struct Command {
  CLI::App* command;
  std::function<int()> run;
};

Command add_plugins_command(CLI::App& app);
Command add_run_command(CLI::App& app, const std::string& command_line);
Command add_query_command(CLI::App& app);
Command add_demo_command(CLI::App& app, const std::string& command_line);
Command add_render_command(CLI::App& app);
Command add_merge_command(CLI::App& app);
// siglab sweep {expand, run, slurm}; the three below are its parts (cmd_sweep*.cpp).
Command add_sweep_command(CLI::App& app);
Command add_sweep_run(CLI::App& sweep);
Command add_sweep_slurm(CLI::App& sweep);

// Merges inputs into out and checks the result (siglab merge; also sweep run --merge).
int merge_into(const std::string& out, const std::vector<std::string>& inputs, bool quiet);
// The running siglab executable (/proc/self/exe): what sweep workers and array tasks run.
std::string self_executable();
// "--plugin-dir ABS" for each directory: what every worker or array task is given, wherever it starts.
std::vector<std::string> plugin_dir_args(const std::vector<std::string>& dirs);
Command add_report_command(CLI::App& app);

}  // namespace siglab::cli
