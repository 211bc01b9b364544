#include <siglab/plugin/registry.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace siglab::plugin {

std::vector<std::string> Registry::search_path(const std::vector<std::string>& explicit_dirs,
                                               const std::string& builtin_dir) {
  std::vector<std::string> dirs = explicit_dirs;
  if (const char* env = std::getenv("SIGLAB_PLUGIN_PATH")) {
    std::stringstream list(env);
    std::string dir;
    while (std::getline(list, dir, ':'))
      if (!dir.empty()) dirs.push_back(dir);
  }
  if (!builtin_dir.empty()) dirs.push_back(builtin_dir);
  return dirs;
}

void Registry::scan_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.path().extension() == ".so") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) add_file(f);
}

void Registry::add_file(const std::string& path) {
  std::string canonical = path;
  std::error_code ec;
  auto c = std::filesystem::weakly_canonical(path, ec);
  if (!ec) canonical = c.string();
  // The same file reached through two directories is one library.
  for (const auto& comp : components_)
    if (comp.library->path() == canonical) return;
  try {
    auto library = Library::load(canonical);
    std::vector<Component> checked;
    const auto& d = library->descriptor();
    for (uint32_t i = 0; i < d.component_count; ++i) checked.push_back(check_component(library, d.components[i]));
    for (const auto& comp : checked)
      for (const auto& existing : components_)
        if (existing.name() == comp.name() && existing.kind() == comp.kind())
          throw PluginError(canonical + ": duplicate component name '" + comp.name() + "' (" +
                            kind_name(comp.kind()) + ", already provided by " + existing.library->path() + ")");
    components_.insert(components_.end(), checked.begin(), checked.end());
  } catch (const std::exception& e) {
    rejected_.push_back({canonical, e.what()});
  }
}

const Component& Registry::find(int32_t kind, const std::string& name) const {
  std::string available;
  for (const auto& comp : components_) {
    if (comp.kind() != kind) continue;
    if (comp.name() == name) return comp;
    available += (available.empty() ? "" : ", ") + comp.name();
  }
  std::string message = std::string("unknown ") + kind_name(kind) + " '" + name + "' (available: " +
                        (available.empty() ? "none" : available) + ")";
  for (const auto& r : rejected_) message += "\n  refused: " + r.reason;
  throw PluginError(message);
}

}  // namespace siglab::plugin
