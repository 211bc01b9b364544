#include "cli_common.hpp"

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

}  // namespace siglab::cli
