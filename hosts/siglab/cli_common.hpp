// What the siglab subcommands share: exit codes, plugin discovery, build facts.
#pragma once

#include "plugin/registry.hpp"

#include <string>
#include <vector>

namespace siglab {
extern const char* const kGitRevision;
extern const char* const kVersion;
}  // namespace siglab

namespace siglab::cli {

// Exit codes every subcommand uses.
constexpr int kExitOk = 0;
constexpr int kExitRunFailed = 1;    // the run started and failed (recorded as failed)
constexpr int kExitUsage = 2;        // bad arguments, config or plugin: nothing was written
constexpr int kExitInterrupted = 130;

// The built-in plugin directory: <dir of the executable>/../lib/siglab/plugins.
std::string builtin_plugin_dir();
// Scans --plugin-dir entries, SIGLAB_PLUGIN_PATH, then the built-in directory.
plugin::Registry load_registry(const std::vector<std::string>& plugin_dirs);

}  // namespace siglab::cli
