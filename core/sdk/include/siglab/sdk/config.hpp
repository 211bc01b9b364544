// siglab sdk: reading a plugin's JSON config against its own schema.
//
// The host validates a config against the plugin's config_schema before it creates the plugin,
// but a plugin can also be built directly (tests, benchmarks, other hosts), so every plugin
// checks what it reads. ConfigReader does the checks they all share, with the schema as the one
// list of known keys:
//
//   sdk::ConfigReader r(json, "sac", Sac::config_schema);   // unknown key -> SIGLAB_E_BAD_CONFIG
//   c.tau = r.get("tau", c.tau);                            // missing -> fallback; wrong type -> error
//   c.hidden = r.widths("hidden", c.hidden);                // non-empty, each in 1..65536
//   r.require(c.tau >= 0 && c.tau <= 1, "tau must be in [0, 1]");
//
// Every error names the plugin and the key: "sac config: tau has the wrong type".
//
// A plugin that is another one with more keys or other defaults (GQE is SAC with a lambda-return
// target) writes its schema as a JSON merge patch (RFC 7386) on the other's: extend_schema.
#pragma once

#include <siglab/sdk/types.hpp>

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace siglab::sdk {

class ConfigReader {
 public:
  // schema: a JSON schema whose "properties" are the keys this config may hold.
  ConfigReader(const nlohmann::json& config, std::string owner, const char* schema)
      : config_(config), owner_(std::move(owner)) {
    if (!config_.is_object()) fail("not an object");
    const nlohmann::json s = nlohmann::json::parse(schema);
    const nlohmann::json& properties = s.at("properties");
    for (const auto& [key, value] : config_.items())
      if (!properties.contains(key)) fail("unknown key \"" + key + "\"");
  }

  bool has(const char* key) const { return config_.contains(key); }

  template <class T>
  T get(const char* key, T fallback) const {
    if (!config_.contains(key)) return fallback;
    try {
      return config_.at(key).get<T>();
    } catch (const nlohmann::json::exception&) {
      fail(std::string(key) + " has the wrong type");
    }
  }

  // Hidden-layer widths: at least one layer, each in 1..65536.
  std::vector<int> widths(const char* key, std::vector<int> fallback) const {
    std::vector<int> w = get(key, std::move(fallback));
    require(!w.empty(), std::string(key) + " needs at least one layer");
    for (int h : w) require(h > 0 && h <= 65536, std::string(key) + " widths must be in 1..65536");
    return w;
  }

  // One of a fixed set of names, returned as the matching value.
  template <class T>
  T choice(const char* key, T fallback, std::initializer_list<std::pair<const char*, T>> options) const {
    if (!config_.contains(key)) return fallback;
    const std::string s = get<std::string>(key, "");
    std::string names;
    for (const auto& [name, value] : options) {
      if (s == name) return value;
      names += (names.empty() ? "\"" : ", \"") + std::string(name) + "\"";
    }
    fail(std::string(key) + " must be one of " + names);
  }

  void require(bool ok, const std::string& what) const {
    if (!ok) fail(what);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(SIGLAB_E_BAD_CONFIG, owner_ + " config: " + what);
  }

 private:
  const nlohmann::json& config_;
  std::string owner_;
};

// base with patch merged in (RFC 7386): new properties are added, a property's fields (say its
// "default" or "description") replaced, everything else kept.
inline std::string extend_schema(const char* base, const char* patch) {
  nlohmann::json schema = nlohmann::json::parse(base);
  schema.merge_patch(nlohmann::json::parse(patch));
  return schema.dump();
}

}  // namespace siglab::sdk
