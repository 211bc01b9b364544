// siglab run: one experiment (env + algorithm + optional generator) into the database, or the
// continuation of a stopped one from its checkpoint (--resume, or a sweep cell run again).
//
// Everything that can be wrong with the user's input (the file, a key, a plugin name, a value a
// plugin refuses, a checkpoint that does not fit) is found before the database is written, so a
// bad config writes nothing and a bad checkpoint leaves the run as it was.
#include "cli_common.hpp"
#include "commands.hpp"
#include "platform_info.hpp"
#include "progress.hpp"
#include "run_signals.hpp"

#include <siglab/db/experiment_db.hpp>
#include <siglab/plugin/sha256.hpp>
#include <siglab/run/checkpoint.hpp>
#include <siglab/run/session.hpp>
#include <siglab/run/trainer.hpp>
#include <siglab/sweep/manifest.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

namespace siglab::cli {
namespace {

struct Options {
  std::string config_path, db = "siglab.db";
  std::string manifest;  // with index: the config is cell `index` of a sweep manifest
  size_t index = 0;
  std::vector<std::string> sets, plugin_dirs;
  std::optional<uint64_t> seed;
  int64_t resume = 0;  // > 0: continue this run of --db from its checkpoint
  bool quiet = false;
};

// Checkpoints name the build that wrote them: a rebuilt siglab may lay out its state otherwise.
std::string host_build() { return plugin::sha256_file("/proc/self/exe"); }

// The run to continue, if any: --resume's, or a sweep cell's newest unfinished attempt when it
// left a checkpoint that this build, config and plugins can load. Without one the cell starts a
// new attempt, as before checkpoints existed; so does a cell whose checkpoint another build wrote
// (a sweep spread over sessions with a rebuild between them would otherwise be refused for good).
// An explicit --resume is never redirected: a checkpoint that does not fit is refused.
int64_t run_to_resume(const Options& o, const std::string& run_key, const run::Session& session) {
  if (o.resume > 0) return o.resume;
  if (run_key.empty() || !std::filesystem::exists(o.db)) return 0;
  const auto database = db::Database::open(o.db);
  const int64_t id = db::latest_unfinished_run(database, run_key);
  const std::string path = run::checkpoint_path(o.db, id);
  if (id <= 0 || !std::filesystem::exists(path)) return 0;
  try {
    const run::Checkpoint c = run::read_checkpoint(path);
    run::check_identity(path, c.identity,
                        run::checkpoint_identity(id, host_build(), session.config(), session.plugins_json()));
    return id;
  } catch (const run::CheckpointError& e) {
    std::cerr << "siglab run: cell " << run_key << ": not resuming run " << id << " (" << e.what()
              << "); starting a new attempt\n";
    return 0;
  }
}

// "-3", "x" or 2^64 are not seeds: said with the option's name, exit 2 (CLI11 reports it).
uint64_t parse_seed(const std::string& text) {
  size_t used = 0;
  long long v = -1;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
  }
  if (used != text.size() || v < 0)
    throw CLI::ValidationError("--seed", "'" + text + "' is not a seed: give an integer from 0 to 9223372036854775807");
  return uint64_t(v);
}

// A failed run: kExitRunFailed, or kExitStorage when the failure was the database's own or its
// record could not be written.
int finish_failed(db::RunWriter& writer, const std::exception& e, int64_t env_steps) {
  const auto* db_error = dynamic_cast<const db::DbError*>(&e);
  const bool storage = db_error != nullptr && db_error->storage_failure();
  if (!record_end("siglab run", writer, db::RunStatus::Failed, e.what(), env_steps) || storage) return kExitStorage;
  return kExitRunFailed;
}

// The removed checkpoint of a finished run is of no more use; its directory goes once empty.
void remove_checkpoint(const std::string& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
  std::filesystem::remove(std::filesystem::path(path).parent_path(), ec);  // fails (kept) if not empty
}

int run_experiment(const Options& o, const std::string& command_line) {
  // 1. The config and the plugins: any error here is the user's, and nothing is written.
  std::unique_ptr<run::Session> session;
  std::string run_key;
  int64_t resume_id = 0;
  try {
    nlohmann::json raw;
    if (o.resume > 0) {
      // The run's own stored config: the continuation is the same run, so nothing is overridden.
      const auto stored = db::stored_run(db::Database::open(o.db, db::OpenMode::ReadOnly), o.resume);
      if (stored.status == "finished")
        throw run::ConfigError(o.db + ": run " + std::to_string(o.resume) + " has finished; there is nothing to resume");
      raw = nlohmann::json::parse(stored.config_json);
      run_key = stored.run_key;
    } else if (!o.manifest.empty()) {
      const auto cell = sweep::read_manifest_cell(o.manifest, o.index);
      raw = cell.config;
      run_key = cell.key;
    } else {
      if (o.config_path.empty()) throw run::ConfigError("give a CONFIG file, or --manifest M --index I");
      raw = run::load_json_file(o.config_path);
    }
    if (!raw.is_object())
      throw run::ConfigError((o.manifest.empty() ? o.config_path : o.manifest) + ": the config must be a JSON object");
    for (const auto& s : o.sets) run::apply_override(raw, s);
    if (o.seed) raw["seed"] = *o.seed;
    auto config = run::resolve_run_config(raw);
    const auto registry = load_registry(o.plugin_dirs);
    session = std::make_unique<run::Session>(std::move(config), registry);
    resume_id = run_to_resume(o, run_key, *session);
  } catch (const std::exception& e) {
    std::cerr << "siglab run: " << e.what() << "\n";
    return kExitUsage;
  }
  const auto& config = session->config();

  // 2. The database and the run row: a new one, or the stopped one with its checkpoint loaded.
  std::unique_ptr<db::Database> database;
  std::unique_ptr<db::RunWriter> writer;
  std::optional<run::Checkpoint> checkpoint;
  run::CheckpointPlan plan;
  try {
    const std::string build = host_build();
    database = std::make_unique<db::Database>(db::Database::open(o.db));
    if (resume_id > 0) {
      plan.path = run::checkpoint_path(o.db, resume_id);
      plan.identity = run::checkpoint_identity(resume_id, build, config, session->plugins_json());
      checkpoint = run::read_checkpoint(plan.path);
      run::check_identity(plan.path, checkpoint->identity, plan.identity);
      writer = std::make_unique<db::RunWriter>(*database, resume_id);
    } else {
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
      info.run_key = run_key;
      writer = std::make_unique<db::RunWriter>(*database, info);
      writer->event(0, 0, "platform", platform_payload().dump());
      plan.path = run::checkpoint_path(o.db, writer->run_id());
      plan.identity = run::checkpoint_identity(writer->run_id(), build, config, session->plugins_json());
    }
  } catch (const db::DbError& e) {
    std::cerr << "siglab run: " << e.what() << "\n";
    return e.storage_failure() ? kExitStorage : kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "siglab run: " << e.what() << "\n";
    return kExitUsage;
  }

  // 3. The loop. A stop signal ends it at the next timestep, checkpoints and marks it interrupted.
  const std::atomic<bool>* stop = install_stop_signals();
  if (!o.quiet)
    std::cerr << "siglab: run " << writer->run_id() << ": " << config.algorithm.name << " on " << config.env.name
              << (config.generator ? " with " + config.generator->name : std::string()) << ", seed " << config.seed
              << ", " << config.trainer.total_timesteps << " timesteps -> " << o.db << "\n";
  ProgressPrinter printer;
  std::unique_ptr<run::Trainer> trainer;
  try {
    trainer = std::make_unique<run::Trainer>(config, session->parts(), *writer, session->metrics(), stop,
                                             [&](const run::Progress& p) {
                                               if (!o.quiet) printer.update(p);
                                             },
                                             &plan);
    session->attach(*trainer);
    if (checkpoint) {
      trainer->restore(*checkpoint, plan.path);
      const nlohmann::json payload = {{"checkpoint", plan.path}, {"phase", int(checkpoint->phase)}};
      db::resume_run(*database, resume_id, checkpoint->marks, checkpoint->timestep, checkpoint->env_steps,
                     payload.dump());
      // A resume may run on another machine (the checkpoint asks for the same build, not the same
      // CPU): say where this part ran.
      writer->event(checkpoint->timestep, checkpoint->env_steps, "platform", platform_payload().dump());
      if (!o.quiet)
        std::cerr << "siglab: resuming run " << resume_id << " at timestep " << checkpoint->timestep << " from "
                  << plan.path << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "siglab run: " << e.what() << "\n";
    if (!checkpoint) return finish_failed(*writer, e, 0);
    // A resume refused: nothing of the run has changed, it stays as it was for another try.
    writer->detach();
    return kExitUsage;
  }
  try {
    const run::Summary s = trainer->run();
    printer.finish();
    if (s.interrupted) {
      std::string why = stop_signal_name();
      if (why.empty()) why = "a stop request";
      if (!record_end("siglab run", *writer, db::RunStatus::Interrupted,
                      "interrupted by " + why + " at timestep " + std::to_string(s.timesteps), s.env_steps))
        return kExitStorage;
      std::cerr << "siglab: run " << writer->run_id() << " interrupted by " << why << " at timestep " << s.timesteps
                << "; everything up to it is in " << o.db;
      if (s.checkpointed_at >= 0)
        std::cerr << "; continue it with: siglab run --resume " << writer->run_id() << " --db " << o.db;
      std::cerr << "\n";
      return kExitInterrupted;
    }
    if (!record_end("siglab run", *writer, db::RunStatus::Finished, "", s.env_steps)) return kExitStorage;
    remove_checkpoint(plan.path);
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
    std::cerr << "siglab run: run " << writer->run_id() << " failed: " << e.what() << "\n";
    return finish_failed(*writer, e, trainer->env_steps());
  }
}

}  // namespace

Command add_run_command(CLI::App& app, const std::string& command_line) {
  auto* cmd = app.add_subcommand("run", "Run one experiment from a JSON config into the database");
  auto o = std::make_shared<Options>();
  auto* config = cmd->add_option("config", o->config_path, "Run config (JSON), e.g. experiments/quickstart.json");
  auto* set = cmd->add_option("--set", o->sets, "Override a config key: dotted.key=value (JSON value, else a string); repeatable");
  // A string first, so "-3" is named as not a seed instead of being read as an option or wrapped.
  auto* seed = cmd->add_option_function<std::string>(
      "--seed", [o](const std::string& text) { o->seed = parse_seed(text); }, "Override the config's seed (0 to 2^63-1)");
  // A manifest cell is run exactly as expanded: its key names that config, so no overrides.
  auto* manifest = cmd->add_option("--manifest", o->manifest, "Sweep manifest (siglab sweep expand); run cell --index")
                       ->excludes(config)->excludes(set)->excludes(seed);
  cmd->add_option("--index", o->index, "The manifest cell to run (0-based line number)")->needs(manifest);
  cmd->add_option("--resume", o->resume, "Continue this run (run_id in --db) from its checkpoint")
      ->excludes(config)->excludes(set)->excludes(seed)->excludes(manifest)->check(CLI::PositiveNumber);
  cmd->add_option("--db", o->db, "Database file (created if missing)")->capture_default_str();
  cmd->add_option("--plugin-dir", o->plugin_dirs, "Also load plugins from this directory or file (repeatable)");
  cmd->add_flag("--quiet", o->quiet, "No progress line or summary");
  return {cmd, [o, command_line] { return run_experiment(*o, command_line); }};
}

}  // namespace siglab::cli
