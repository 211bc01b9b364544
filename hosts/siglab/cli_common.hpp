// What the siglab subcommands share: exit codes, plugin discovery, build facts.
#pragma once

#include <siglab/db/experiment_db.hpp>
#include <siglab/plugin/instances.hpp>
#include <siglab/plugin/registry.hpp>

#include <nlohmann/json.hpp>

#include <memory>

#include <string>
#include <vector>

namespace siglab {
extern const char* const kGitRevision;
extern const char* const kVersion;
// How this executable was built (cmake/WriteBuildInfo.cmake): "GNU 12.2.0", "Release", the
// project-wide compile flags, whether they include -march=native (SIGLAB_NATIVE) and the
// architecture the compiler resolved it to on the build machine ("" when not native).
extern const char* const kCompiler;
extern const char* const kBuildType;
extern const char* const kBuildFlags;
extern const bool kNativeBuild;
extern const char* const kNativeArch;
}  // namespace siglab

namespace siglab::cli {

// Exit codes every subcommand uses.
constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 1;    // the run started and failed (recorded as failed)
constexpr int kExitUsage = 2;        // bad arguments, config or plugin: nothing was written
constexpr int kExitStorage = 3;      // the database could not be written (disk full, I/O error, lock)
constexpr int kExitInterrupted = 130;

// The built-in plugin directory: <dir of the executable>/../lib/siglab/plugins.
std::string builtin_plugin_dir();
// Scans --plugin-dir entries, SIGLAB_PLUGIN_PATH, then the built-in directory.
plugin::Registry load_registry(const std::vector<std::string>& plugin_dirs);

// An env instance for the commands that drive an env directly (demo, render): its config is built
// from --set entries and validated against the plugin's schema ("env.config.<key>: ..." errors).
// config_out receives the resolved config. Throws ConfigError or PluginError.
std::unique_ptr<plugin::EnvInstance> make_env(const plugin::Registry& registry, const std::string& name,
                                              const std::vector<std::string>& sets, uint64_t seed,
                                              nlohmann::json* config_out = nullptr);

// Records how a run ended (RunWriter::finish_safely). false: the database could not take it,
// said on stderr after `command`; the rows up to the last successful write are in the file.
bool record_end(const char* command, db::RunWriter& writer, db::RunStatus status, const std::string& reason,
                int64_t env_steps);

// Before a command writes the file `out` (given as option `flag`): refuses an output that is one
// of the command's inputs, a directory, or any SQLite database, so that no command can destroy a
// database by a slip of the arguments. Throws run::ConfigError naming the option.
void refuse_overwrite(const std::string& flag, const std::string& out, const std::vector<std::string>& inputs = {});

}  // namespace siglab::cli
