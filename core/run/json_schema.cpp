#include <siglab/run/json_schema.hpp>

#include <cmath>
#include <limits>

namespace siglab::run {
namespace {

using nlohmann::json;

std::string type_of(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "boolean";
  if (v.is_number_integer() || v.is_number_unsigned()) return "integer";
  if (v.is_number()) {
    const double d = v.get<double>();
    return std::floor(d) == d && std::isfinite(d) ? "integer-valued number" : "number";
  }
  if (v.is_string()) return "string";
  if (v.is_array()) return "array";
  return "object";
}

bool has_type(const json& v, const std::string& type) {
  if (type == "number") return v.is_number();
  if (type == "integer") return v.is_number_integer() || v.is_number_unsigned() ||
                                (v.is_number_float() && type_of(v) == "integer-valued number");
  if (type == "boolean") return v.is_boolean();
  if (type == "string") return v.is_string();
  if (type == "array") return v.is_array();
  if (type == "object") return v.is_object();
  if (type == "null") return v.is_null();
  return false;
}

std::string shown(const json& v) {
  std::string s = v.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw ConfigError((path.empty() ? std::string("config") : path) + ": " + what);
}

std::string child(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

// Whether the schema allows integers but not other numbers: such a value is read with an integer
// get<>(), so it must fit in int64 before any cast (2^64-1 would wrap to -1, 1e20 is undefined).
bool integer_only(const json& schema) {
  const auto t = schema.find("type");
  if (t == schema.end()) return false;
  bool integer = false, number = false;
  for (const auto& name : t->is_array() ? *t : json::array({*t})) {
    integer = integer || name == "integer";
    number = number || name == "number";
  }
  return integer && !number;
}

void check_int64_range(const json& value, const std::string& path) {
  constexpr double kLimit = 9223372036854775808.0;  // 2^63
  const bool too_big = value.is_number_unsigned()
                           ? value.get<uint64_t>() > uint64_t(std::numeric_limits<int64_t>::max())
                           : value.is_number_float() && (value.get<double>() >= kLimit || value.get<double>() < -kLimit);
  if (too_big)
    fail(path, shown(value) + " is out of range for an integer (at most 9223372036854775807, and the key's own maximum)");
}

}  // namespace

json validate(const json& schema, const json& value, const std::string& path) {
  if (!schema.is_object()) return value;

  if (auto t = schema.find("type"); t != schema.end()) {
    bool ok = false;
    std::string expected;
    for (const auto& name : t->is_array() ? *t : json::array({*t})) {
      ok = ok || has_type(value, name.get<std::string>());
      expected += (expected.empty() ? "" : " or ") + name.get<std::string>();
    }
    if (!ok) fail(path, "expected " + expected + ", got " + type_of(value) + " " + shown(value));
  }
  if (auto e = schema.find("enum"); e != schema.end()) {
    bool ok = false;
    for (const auto& option : *e) ok = ok || option == value;
    if (!ok) fail(path, shown(value) + " is not one of " + e->dump());
  }
  if (value.is_number()) {
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail(path, "must be finite");
    if (integer_only(schema)) check_int64_range(value, path);
    if (auto m = schema.find("minimum"); m != schema.end() && v < m->get<double>())
      fail(path, shown(value) + " is below the minimum " + m->dump());
    if (auto m = schema.find("maximum"); m != schema.end() && v > m->get<double>())
      fail(path, shown(value) + " is above the maximum " + m->dump());
  }

  json out = value;
  if (value.is_number_float() && integer_only(schema)) out = value.get<int64_t>();

  if (value.is_array()) {
    if (auto m = schema.find("maxItems"); m != schema.end() && value.size() > m->get<size_t>())
      fail(path, std::to_string(value.size()) + " items, more than the maximum " + m->dump());
    if (auto m = schema.find("minItems"); m != schema.end() && value.size() < m->get<size_t>())
      fail(path, std::to_string(value.size()) + " items, fewer than the minimum " + m->dump());
    if (auto items = schema.find("items"); items != schema.end())
      for (size_t i = 0; i < value.size(); ++i) out[i] = validate(*items, value[i], path + "[" + std::to_string(i) + "]");
  }

  if (value.is_object()) {
    const json properties = schema.value("properties", json::object());
    const bool closed = schema.contains("additionalProperties") && schema["additionalProperties"] == false;
    for (const auto& [key, v] : value.items()) {
      if (auto p = properties.find(key); p != properties.end()) {
        out[key] = validate(*p, v, child(path, key));
      } else if (closed) {
        std::string known;
        for (const auto& [k, unused] : properties.items()) known += (known.empty() ? "" : ", ") + k;
        fail(child(path, key), "unknown key (known: " + (known.empty() ? std::string("none") : known) + ")");
      }
    }
    for (const auto& name : schema.value("required", json::array()))
      if (!value.contains(name.get<std::string>())) fail(child(path, name.get<std::string>()), "required key is missing");
    for (const auto& [key, p] : properties.items()) {
      if (out.contains(key)) continue;
      if (p.contains("default")) out[key] = validate(p, p["default"], child(path, key));
      else if (p.value("type", json()) == "object" && p.contains("properties"))
        out[key] = validate(p, json::object(), child(path, key));
    }
  }
  return out;
}

}  // namespace siglab::run
