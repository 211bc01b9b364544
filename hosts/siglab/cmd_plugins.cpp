// siglab plugins: every component found, and every library refused with the reason.
#include "cli_common.hpp"
#include "commands.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

namespace siglab::cli {

Command add_plugins_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("plugins", "List the plugins found: kind, name, version, file and config schema");
  struct Options {
    std::vector<std::string> plugin_dirs;
    bool json = false;
    bool strict = false;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--plugin-dir", o->plugin_dirs, "Also load plugins from this directory or file (repeatable)");
  cmd->add_flag("--json", o->json, "Print JSON, with each component's config schema");
  cmd->add_flag("--strict", o->strict, "Exit with code 2 when a library was refused (for CI and install checks)");
  return {cmd, [o] {
            const auto registry = load_registry(o->plugin_dirs);
            // stdout stays the listing (a script may parse it); stderr says that some were refused.
            const auto refused_note = [&] {
              const std::size_t n = registry.rejected().size();
              if (n == 0) return kExitOk;
              std::fprintf(stderr, "siglab plugins: %zu librar%s refused (listed with the reason)%s\n", n,
                           n == 1 ? "y was" : "ies were", o->strict ? "; --strict: exit code 2" : "");
              return o->strict ? kExitUsage : kExitOk;
            };
            if (o->json) {
              nlohmann::json out = {{"components", nlohmann::json::array()}, {"refused", nlohmann::json::array()}};
              for (const auto& c : registry.components())
                out["components"].push_back({{"kind", plugin::kind_name(c.kind())}, {"name", c.name()},
                                             {"version", c.version()}, {"description", c.description()},
                                             {"file", c.library->path()}, {"sha256", c.library->sha256()},
                                             {"config_schema", nlohmann::json::parse(c.schema())}});
              for (const auto& r : registry.rejected()) out["refused"].push_back({{"file", r.path}, {"reason", r.reason}});
              std::cout << out.dump(2) << "\n";
              std::cout.flush();
              return refused_note();
            }
            std::printf("%-10s %-14s %-8s %s\n", "KIND", "NAME", "VERSION", "FILE");
            for (const auto& c : registry.components())
              std::printf("%-10s %-14s %-8s %s\n    %s\n", plugin::kind_name(c.kind()), c.name().c_str(),
                          c.version().c_str(), c.library->path().c_str(), c.description().c_str());
            if (registry.components().empty()) std::printf("(no plugins found)\n");
            for (const auto& r : registry.rejected()) std::printf("refused: %s\n", r.reason.c_str());
            std::fflush(stdout);
            return refused_note();
          }};
}

}  // namespace siglab::cli
