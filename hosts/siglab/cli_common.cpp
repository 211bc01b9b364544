#include "cli_common.hpp"

#include "run/json_schema.hpp"
#include "run/run_config.hpp"

#include <filesystem>

namespace siglab::cli {

std::string builtin_plugin_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path().parent_path() / SIGLAB_PLUGIN_SUBDIR).string();
}

plugin::Registry load_registry(const std::vector<std::string>& plugin_dirs) {
  plugin::Registry registry;
  // An entry may name a single library file as well as a directory.
  for (const auto& dir : plugin::Registry::search_path(plugin_dirs, builtin_plugin_dir())) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(dir, ec)) registry.add_file(dir);
    else registry.scan_directory(dir);
  }
  return registry;
}

std::unique_ptr<plugin::EnvInstance> make_env(const plugin::Registry& registry, const std::string& name,
                                              const std::vector<std::string>& sets, uint64_t seed,
                                              nlohmann::json* config_out) {
  nlohmann::json config = nlohmann::json::object();
  for (const auto& s : sets) run::apply_override(config, s);
  const auto& component = registry.find(SIGLAB_KIND_ENV, name);
  config = run::validate(nlohmann::json::parse(component.schema()), config, "env.config");
  if (config_out) *config_out = config;
  return std::make_unique<plugin::EnvInstance>(component, config.dump(), seed, nullptr);
}

}  // namespace siglab::cli
