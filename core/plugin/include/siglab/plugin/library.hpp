// One plugin library on disk: inspected, loaded and version-checked, or refused with a reason.
#pragma once

#include <siglab/abi/plugin.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace boost::dll {
class shared_library;
}

namespace siglab::plugin {

// A library or component the host will not use; the message names the file and what is wrong.
// status: what the plugin call returned (SIGLAB_E_NUMERIC marks a NaN abort), or INTERNAL.
class PluginError : public std::runtime_error {
 public:
  explicit PluginError(const std::string& message, siglab_status status = SIGLAB_E_INTERNAL)
      : std::runtime_error(message), status_(status) {}
  siglab_status status() const { return status_; }

 private:
  siglab_status status_;
};

struct Component;

// A loaded library. Kept alive by shared_ptr in every Component and instance made from it, so the
// code of a plugin is never unmapped while anything of it is in use.
class Library {
 public:
  // Inspects the ELF for the entry symbol before running any plugin code, loads with RTLD_NOW
  // (missing symbols fail here, not mid-run), calls the entry and checks versions and sizes.
  // Throws PluginError("FILE: reason") for anything it refuses.
  static std::shared_ptr<Library> load(const std::string& path);
  ~Library();

  const std::string& path() const { return path_; }
  const std::string& sha256() const { return sha256_; }
  const siglab_plugin_descriptor& descriptor() const { return *descriptor_; }

 private:
  Library() = default;
  std::string path_;
  std::string sha256_;
  std::unique_ptr<boost::dll::shared_library> handle_;
  const siglab_plugin_descriptor* descriptor_ = nullptr;
};

// One component of a loaded library, checked for its kind's table.
struct Component {
  std::shared_ptr<Library> library;
  const siglab_component* c = nullptr;
  int32_t kind() const { return c->kind; }
  std::string name() const { return c->name; }
  std::string version() const { return c->version ? c->version : ""; }
  std::string description() const { return c->description ? c->description : ""; }
  std::string schema() const { return c->config_schema_json ? c->config_schema_json : "{}"; }
};

// Checks one component's descriptor and function table. Throws PluginError naming the file.
Component check_component(const std::shared_ptr<Library>& library, const siglab_component* c);

const char* kind_name(int32_t kind);  // "env", "algorithm", "generator" or "unknown"

}  // namespace siglab::plugin
