#include "cli_common.hpp"

#include <siglab/run/json_schema.hpp>
#include <siglab/run/run_config.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace siglab::cli {

std::string builtin_plugin_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path().parent_path() / SIGLAB_PLUGIN_SUBDIR).string();
}

plugin::Registry load_registry(const std::vector<std::string>& plugin_dirs) {
  // A directory the user named and that is not there is a typo, not an empty directory.
  for (const auto& dir : plugin_dirs) {
    std::error_code ec;
    if (!std::filesystem::exists(dir, ec)) throw run::ConfigError("--plugin-dir " + dir + ": no such directory or file");
  }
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

namespace {

bool is_sqlite_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[16] = {0};
  in.read(magic, sizeof magic);
  return in.gcount() == sizeof magic && std::memcmp(magic, "SQLite format 3", 16) == 0;
}

}  // namespace

bool record_end(const char* command, db::RunWriter& writer, db::RunStatus status, const std::string& reason,
                int64_t env_steps) {
  const std::string error = writer.finish_safely(status, reason, env_steps);
  if (error.empty()) return true;
  std::cerr << command << ": run " << writer.run_id() << ": the database could not be written: " << error << "\n";
  return false;
}

void refuse_overwrite(const std::string& flag, const std::string& out, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (out.empty()) throw run::ConfigError(flag + ": empty path");
  for (const auto& in : inputs)
    if (fs::equivalent(out, in, ec) || fs::absolute(out, ec).lexically_normal() == fs::absolute(in, ec).lexically_normal())
      throw run::ConfigError(flag + " " + out + ": is the input " + in + "; refusing to write over it");
  if (fs::is_directory(out, ec)) throw run::ConfigError(flag + " " + out + ": is a directory");
  if (is_sqlite_file(out)) throw run::ConfigError(flag + " " + out + ": is an SQLite database; refusing to write over it");
}

}  // namespace siglab::cli
