// The subcommands. Each add_* declares its options on the app and returns how to run it.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace siglab::cli {

struct Command {
  CLI::App* command;
  std::function<int()> run;
};

Command add_plugins_command(CLI::App& app);
Command add_run_command(CLI::App& app, const std::string& command_line);
Command add_query_command(CLI::App& app);
Command add_demo_command(CLI::App& app, const std::string& command_line);

}  // namespace siglab::cli
