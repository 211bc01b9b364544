// siglab: run RL experiments from plugins and record them in an SQLite database.
#include "cli_common.hpp"
#include "commands.hpp"

#include <CLI/CLI.hpp>

int main(int argc, char** argv) {
  CLI::App app{"siglab: RL experiments with plugin algorithms, environments and sample generators,\n"
               "recorded in an SQLite experiment database."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(siglab::kVersion) + " (" + siglab::kGitRevision + ")");

  auto plugins = siglab::cli::add_plugins_command(app);
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
  auto run = siglab::cli::add_run_command(app, command_line);
  auto query = siglab::cli::add_query_command(app);
  auto demo = siglab::cli::add_demo_command(app, command_line);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : siglab::cli::kExitUsage;
  }
  if (app.got_subcommand(plugins.command)) return plugins.run();
  if (app.got_subcommand(run.command)) return run.run();
  if (app.got_subcommand(query.command)) return query.run();
  if (app.got_subcommand(demo.command)) return demo.run();
  return siglab::cli::kExitUsage;
}
