// siglab run: one experiment (env + algorithm + optional generator) into the database.
//
// Everything that can be wrong with the user's input (the file, a key, a plugin name, a value a
// plugin refuses) is found before the database is opened, so a bad config writes nothing.
#include "cli_common.hpp"
#include "commands.hpp"
#include "progress.hpp"

#include "db/experiment_db.hpp"
#include "run/session.hpp"
#include "run/trainer.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>

namespace siglab::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};

extern "C" void on_signal(int sig) {
  g_signal.store(sig);
  g_stop.store(true);
}

std::string hostname() {
  char name[256] = {0};
  return gethostname(name, sizeof name - 1) == 0 ? name : "unknown";
}

struct Options {
  std::string config_path, db = "siglab.db";
  std::vector<std::string> sets, plugin_dirs;
  int64_t seed = -1;
  bool quiet = false;
};

int run_experiment(const Options& o, const std::string& command_line) {
  // 1. The config and the plugins: any error here is the user's, and nothing is written.
  std::unique_ptr<run::Session> session;
  try {
    nlohmann::json raw = run::load_json_file(o.config_path);
    if (!raw.is_object()) throw run::ConfigError(o.config_path + ": the config must be a JSON object");
    for (const auto& s : o.sets) run::apply_override(raw, s);
    if (o.seed >= 0) raw["seed"] = o.seed;
    auto config = run::resolve_run_config(raw);
    const auto registry = load_registry(o.plugin_dirs);
    session = std::make_unique<run::Session>(std::move(config), registry);
  } catch (const std::exception& e) {
    std::cerr << "siglab run: " << e.what() << "\n";
    return kExitUsage;
  }
  const auto& config = session->config();

  // 2. The database and the run row.
  std::unique_ptr<db::Database> database;
  std::unique_ptr<db::RunWriter> writer;
  try {
    database = std::make_unique<db::Database>(db::Database::open(o.db));
    db::RunInfo info;
    info.experiment = config.experiment;
    info.algorithm = config.algorithm.name;
    info.env = config.env.name;
    info.generator = config.generator ? config.generator->name : "none";
    info.seed = config.seed;
    info.config_json = config.resolved.dump();
    info.plugins_json = session->plugins_json();
    info.switch_mode = config.trainer.schedule.mode;
    info.host = hostname();
    info.git_revision = kGitRevision;
    info.host_version = kVersion;
    info.command_line = command_line;
    info.total_timesteps = config.trainer.total_timesteps;
    writer = std::make_unique<db::RunWriter>(*database, info);
  } catch (const std::exception& e) {
    std::cerr << "siglab run: " << e.what() << "\n";
    return kExitUsage;
  }

  // 3. The loop. SIGINT/SIGTERM end it at the next timestep and mark the run interrupted.
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  if (!o.quiet)
    std::cerr << "siglab: run " << writer->run_id() << ": " << config.algorithm.name << " on " << config.env.name
              << (config.generator ? " with " + config.generator->name : std::string()) << ", seed " << config.seed
              << ", " << config.trainer.total_timesteps << " timesteps -> " << o.db << "\n";
  ProgressPrinter printer;
  int64_t env_steps = 0;
  try {
    run::Trainer trainer(config, session->parts(), *writer, session->metrics(), &g_stop,
                         [&](const run::Progress& p) {
                           env_steps = p.env_steps;
                           if (!o.quiet) printer.update(p);
                         });
    const run::Summary s = trainer.run();
    printer.finish();
    if (s.interrupted) {
      const std::string why = g_signal.load() == SIGTERM ? "SIGTERM" : "SIGINT";
      writer->finish(db::RunStatus::Interrupted, "interrupted by " + why + " at timestep " + std::to_string(s.timesteps),
                     s.env_steps);
      std::cerr << "siglab: run " << writer->run_id() << " interrupted at timestep " << s.timesteps
                << "; everything up to it is in " << o.db << "\n";
      return kExitInterrupted;
    }
    writer->finish(db::RunStatus::Finished, "", s.env_steps);
    if (!o.quiet) {
      std::printf("run %lld finished: %lld timesteps, %lld env steps", (long long)writer->run_id(),
                  (long long)s.timesteps, (long long)s.env_steps);
      if (s.eval_return) std::printf(", final eval return %.2f, success %.2f", *s.eval_return, s.eval_success.value_or(0));
      if (s.switched_at >= 0) std::printf(", switched at t=%lld", (long long)s.switched_at);
      std::printf("\nresults: %s (run_id %lld)\nlook:    siglab query --db %s \"SELECT timestep, env_steps, kind, "
                  "return, success FROM episodes WHERE run_id = %lld AND kind = 'eval'\"\n",
                  o.db.c_str(), (long long)writer->run_id(), o.db.c_str(), (long long)writer->run_id());
    }
    return kExitOk;
  } catch (const std::exception& e) {
    printer.finish();
    writer->finish(db::RunStatus::Failed, e.what(), env_steps);
    std::cerr << "siglab run: run " << writer->run_id() << " failed: " << e.what() << "\n";
    return kExitRunFailed;
  }
}

}  // namespace

Command add_run_command(CLI::App& app, const std::string& command_line) {
  auto* cmd = app.add_subcommand("run", "Run one experiment from a JSON config into the database");
  auto o = std::make_shared<Options>();
  cmd->add_option("config", o->config_path, "Run config (JSON), e.g. experiments/quickstart.json")->required();
  cmd->add_option("--set", o->sets, "Override a config key: dotted.key=value (JSON value, else a string); repeatable");
  cmd->add_option("--seed", o->seed, "Override the config's seed");
  cmd->add_option("--db", o->db, "Database file (created if missing)")->capture_default_str();
  cmd->add_option("--plugin-dir", o->plugin_dirs, "Also load plugins from this directory or file (repeatable)");
  cmd->add_flag("--quiet", o->quiet, "No progress line or summary");
  return {cmd, [o, command_line] { return run_experiment(*o, command_line); }};
}

}  // namespace siglab::cli
