// Finds plugin libraries in directories, loads each once, and keeps the ones that pass every
// check; the others are listed with the reason, so `siglab plugins` can show why.
#pragma once

#include <siglab/plugin/library.hpp>

#include <string>
#include <vector>

namespace siglab::plugin {

struct Rejection {
  std::string path;
  std::string reason;  // starts with the path
};

class Registry {
 public:
  // The search order: explicit directories (--plugin-dir), then SIGLAB_PLUGIN_PATH (':'-separated),
  // then the built-in directory. A component name seen twice is refused the second time.
  static std::vector<std::string> search_path(const std::vector<std::string>& explicit_dirs,
                                              const std::string& builtin_dir);

  // Loads every *.so directly in dir (not recursive), in name order. A missing dir is skipped.
  void scan_directory(const std::string& dir);
  // Loads one file; a refused file lands in rejected(), never throws.
  void add_file(const std::string& path);

  const std::vector<Component>& components() const { return components_; }
  const std::vector<Rejection>& rejected() const { return rejected_; }
  // The component of that kind and name; throws PluginError listing the available names.
  const Component& find(int32_t kind, const std::string& name) const;

 private:
  std::vector<Component> components_;
  std::vector<Rejection> rejected_;
};

}  // namespace siglab::plugin
