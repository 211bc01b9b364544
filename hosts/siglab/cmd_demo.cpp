// siglab demo: runs an env's scripted demonstrator, prints how well it does, and (with --db)
// records the episodes (kind demo) as a run of its own (algorithm "demonstrator").
#include "cli_common.hpp"
#include "commands.hpp"
#include "platform_info.hpp"

#include <siglab/db/experiment_db.hpp>
#include <siglab/run/demonstrations.hpp>
#include <siglab/run/run_config.hpp>

#include <siglab/sdk/random.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

namespace siglab::cli {
namespace {

struct Options {
  std::string env, db;
  std::vector<std::string> sets, plugin_dirs;
  int64_t episodes = 50;
  uint64_t seed = 1;
};

int run_demo(const Options& o, const std::string& command_line) {
  std::unique_ptr<plugin::EnvInstance> env;
  nlohmann::json config = nlohmann::json::object();
  try {
    env = make_env(load_registry(o.plugin_dirs), o.env, o.sets, o.seed, &config);
    if (!env->spec().has_demonstrator) throw run::ConfigError("env '" + o.env + "' has no scripted demonstrator");
  } catch (const std::exception& e) {
    std::cerr << "siglab demo: " << e.what() << "\n";
    return kExitUsage;
  }

  std::unique_ptr<db::Database> database;
  std::unique_ptr<db::RunWriter> writer;
  if (!o.db.empty()) {
    try {
      database = std::make_unique<db::Database>(db::Database::open(o.db));
      db::RunInfo info;
      info.experiment = "demos";
      info.algorithm = "demonstrator";
      info.env = o.env;
      info.seed = o.seed;
      info.config_json = nlohmann::json({{"env", {{"name", o.env}, {"config", config}}}, {"episodes", o.episodes}}).dump();
      info.plugins_json = nlohmann::json::array({{{"kind", "env"}, {"name", o.env},
                                                  {"version", env->component().version()},
                                                  {"file", env->component().library->path()},
                                                  {"sha256", env->component().library->sha256()}}}).dump();
      info.host = hostname();
      info.git_revision = kGitRevision;
      info.host_version = kVersion;
      info.command_line = command_line;
      writer = std::make_unique<db::RunWriter>(*database, info);
      writer->event(0, 0, "platform", platform_payload().dump());
    } catch (const std::exception& e) {
      std::cerr << "siglab demo: " << e.what() << "\n";
      return kExitUsage;
    }
  }

  sdk::Rng rng(o.seed);
  int64_t successes = 0, steps = 0;
  double returns = 0.0;
  try {
    for (int64_t i = 0; i < o.episodes; ++i) {
      const run::DemoEpisode e = run::run_demo_episode(*env, rng.derive(uint64_t(i)));
      successes += e.success;
      returns += e.ret;
      steps += e.length;
      if (writer) writer->episode(0, steps, db::EpisodeKind::Demo, e.ret, e.length, e.success);
    }
  } catch (const std::exception& e) {
    std::cerr << "siglab demo: " << e.what() << "\n";
    if (writer && !record_end("siglab demo", *writer, db::RunStatus::Failed, e.what(), steps)) return kExitStorage;
    return kExitRunFailed;
  }
  const double n = double(std::max<int64_t>(o.episodes, 1));
  std::printf("%s demonstrator, %lld episodes (seed %llu): success rate %.2f, mean return %.2f, mean length %.1f\n",
              o.env.c_str(), (long long)o.episodes, (unsigned long long)o.seed, successes / n, returns / n, steps / n);
  if (writer) {
    if (!record_end("siglab demo", *writer, db::RunStatus::Finished, "", steps)) return kExitStorage;
    std::printf("recorded as run %lld in %s (episodes kind 'demo'); a collector keeps only the successful ones\n",
                (long long)writer->run_id(), o.db.c_str());
  }
  return kExitOk;
}

}  // namespace

Command add_demo_command(CLI::App& app, const std::string& command_line) {
  auto* cmd = app.add_subcommand("demo", "Run an env's scripted demonstrator and report success rate, return, length");
  auto o = std::make_shared<Options>();
  cmd->add_option("--env", o->env, "Env component name, e.g. navigation")->required();
  cmd->add_option("--episodes", o->episodes, "Episodes to run")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o->seed, "Seed of the episodes")->capture_default_str();
  cmd->add_option("--set", o->sets, "Env config key=value (JSON value, else a string); repeatable");
  cmd->add_option("--db", o->db, "Also record the episodes (kind demo) in this database");
  cmd->add_option("--plugin-dir", o->plugin_dirs, "Also load plugins from this directory or file (repeatable)");
  return {cmd, [o, command_line] { return run_demo(*o, command_line); }};
}

}  // namespace siglab::cli
