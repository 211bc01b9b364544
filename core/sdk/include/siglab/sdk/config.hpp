// siglab sdk: reading a plugin's JSON config against its own schema.
//
// The host validates a config against the plugin's config_schema before it creates the plugin,
// but a plugin can also be built directly (tests, benchmarks, other hosts), so every plugin
// checks what it reads. ConfigReader does the checks they all share, with the schema as the one
// list of known keys and the one place a default is written:
//
//   sdk::ConfigReader r(json, "sac", Sac::config_schema);   // unknown key -> SIGLAB_E_BAD_CONFIG
//   c.tau = r.get<float>("tau");                            // missing -> the schema's default
//   r.read("gamma", c.gamma);                               // the same, typed by the field
//   c.hidden = r.widths("hidden");                          // non-empty, each in 1..65536
//   r.require(c.tau >= 0 && c.tau <= 1, "tau must be in [0, 1]");
//
// Every error names the plugin and the key: "sac config: tau has the wrong type". Reading a key
// the schema does not declare, or one without a default that the config leaves out, is an error
// too (the first is a bug in the plugin, SIGLAB_E_INTERNAL). A number is checked against the
// schema's "minimum"/"maximum" and an "integer" against being one, so a plugin built without the
// host (which validates first) gets the same ranges without repeating them.
//
// A plugin that is another one with more keys or other defaults (GQE is SAC with a lambda-return
// target) writes its schema as a JSON merge patch (RFC 7386) on the other's: extend_schema. The
// merged schema then carries its own defaults, which the reader uses.
#pragma once

#include <siglab/sdk/types.hpp>

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace siglab::sdk {

namespace detail {
// For tests: when set, called with every value a ConfigReader resolves, so a test can build a
// plugin from "{}" and compare what it read with its schema's defaults (tests/unit/sdk).
using ConfigObserver = void (*)(void* context, const std::string& owner, const char* key, const nlohmann::json& value);
inline ConfigObserver config_observer = nullptr;
inline void* config_observer_context = nullptr;
}  // namespace detail

class ConfigReader {
 public:
  // schema: a JSON schema whose "properties" are the keys this config may hold (none when it has
  // no "properties": a plugin without settings).
  ConfigReader(const nlohmann::json& config, std::string owner, const char* schema)
      : config_(config), owner_(std::move(owner)) {
    nlohmann::json s;
    try {
      s = nlohmann::json::parse(schema ? schema : "");
    } catch (const nlohmann::json::exception& e) {
      throw Error(SIGLAB_E_INTERNAL, owner_ + " config schema is not JSON: " + e.what());
    }
    if (!s.is_object()) throw Error(SIGLAB_E_INTERNAL, owner_ + " config schema is not a JSON object");
    if (s.contains("properties")) properties_ = s.at("properties");
    if (!properties_.is_object()) throw Error(SIGLAB_E_INTERNAL, owner_ + " config schema: \"properties\" is not an object");
    if (!config_.is_object()) fail("not an object");
    for (const auto& [key, value] : config_.items())
      if (!properties_.contains(key)) fail("unknown key \"" + key + "\"");
  }

  bool has(const char* key) const { return config_.contains(key); }

  // The config's value of key, else its schema default; checked against the schema's type
  // "integer" and its bounds.
  const nlohmann::json& value(const char* key) const {
    const auto p = properties_.find(key);
    if (p == properties_.end())
      throw Error(SIGLAB_E_INTERNAL, owner_ + " config: reads \"" + key + "\", which its schema does not declare");
    const auto d = p->find("default");
    if (!config_.contains(key) && d == p->end()) fail(std::string(key) + " is required (the schema gives no default)");
    const nlohmann::json& v = config_.contains(key) ? config_.at(key) : *d;
    check(key, *p, v);
    if (detail::config_observer) detail::config_observer(detail::config_observer_context, owner_, key, v);
    return v;
  }

  template <class T>
  T get(const char* key) const {
    try {
      return value(key).get<T>();
    } catch (const nlohmann::json::exception&) {
      fail(std::string(key) + " has the wrong type");
    }
  }

  template <class T>
  void read(const char* key, T& out) const {
    out = get<T>(key);
  }

  // A key whose schema gives no default and that the config may leave out.
  template <class T>
  std::optional<T> get_optional(const char* key) const {
    const auto p = properties_.find(key);
    if (p != properties_.end() && !config_.contains(key) && !p->contains("default")) return std::nullopt;
    return get<T>(key);
  }

  // Hidden-layer widths: at least one layer, at most the schema's maxItems, each within its
  // items' minimum and maximum (1..65536 where it gives none).
  std::vector<int> widths(const char* key) const {
    std::vector<int> w = get<std::vector<int>>(key);
    const nlohmann::json& property = properties_.at(key);
    const nlohmann::json items = property.value("items", nlohmann::json::object());
    const int lo = items.value("minimum", 1), hi = items.value("maximum", 65536);
    require(!w.empty(), std::string(key) + " needs at least one layer");
    if (property.contains("maxItems"))
      require(w.size() <= property.at("maxItems").get<std::size_t>(),
              std::string(key) + " has more than " + property.at("maxItems").dump() + " layers");
    for (int h : w)
      require(h >= lo && h <= hi, std::string(key) + " widths must be in " + std::to_string(lo) + ".." + std::to_string(hi));
    return w;
  }

  // One of a fixed set of names, returned as the matching value.
  template <class T>
  T choice(const char* key, std::initializer_list<std::pair<const char*, T>> options) const {
    const std::string s = get<std::string>(key);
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
  void check(const char* key, const nlohmann::json& property, const nlohmann::json& v) const {
    if (property.value("type", "") == "integer" && !v.is_number_integer()) fail(std::string(key) + " must be an integer");
    if (!v.is_number()) return;
    const double x = v.get<double>();
    if (property.contains("minimum") && x < property.at("minimum").get<double>())
      fail(std::string(key) + " must be >= " + property.at("minimum").dump());
    if (property.contains("maximum") && x > property.at("maximum").get<double>())
      fail(std::string(key) + " must be <= " + property.at("maximum").dump());
  }

  const nlohmann::json& config_;
  std::string owner_;
  nlohmann::json properties_ = nlohmann::json::object();
};

// base with patch merged in (RFC 7386): new properties are added, a property's fields (say its
// "default" or "description") replaced, everything else kept.
inline std::string extend_schema(const char* base, const char* patch) {
  nlohmann::json schema = nlohmann::json::parse(base);
  schema.merge_patch(nlohmann::json::parse(patch));
  return schema.dump();
}

}  // namespace siglab::sdk
