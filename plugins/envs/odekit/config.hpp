// odekit: reading a component's config. The host validates the config against the schema and
// fills every default; callers that bypass it (tests, benchmarks passing "{}") get the same
// defaults and the same range checks from here, so a bad value is always SIGLAB_E_BAD_CONFIG.
#pragma once

#include <nlohmann/json.hpp>

#include <siglab/sdk/types.hpp>

#include <cstdint>
#include <string>

namespace odekit {

// An integer config value in [lo, hi], or fallback when absent.
inline int64_t config_int(const nlohmann::json& config, const char* key, int64_t fallback, int64_t lo, int64_t hi) {
  int64_t v = fallback;
  if (config.is_object() && config.contains(key)) {
    const nlohmann::json& j = config.at(key);
    if (!j.is_number_integer())
      throw siglab::sdk::Error(SIGLAB_E_BAD_CONFIG, std::string("config '") + key + "' must be an integer");
    v = j.get<int64_t>();
  }
  if (v < lo || v > hi)
    throw siglab::sdk::Error(SIGLAB_E_BAD_CONFIG, std::string("config '") + key + "' must be in [" +
                                                      std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

// A number config value in [lo, hi], or fallback when absent.
inline double config_number(const nlohmann::json& config, const char* key, double fallback, double lo, double hi) {
  double v = fallback;
  if (config.is_object() && config.contains(key)) {
    const nlohmann::json& j = config.at(key);
    if (!j.is_number())
      throw siglab::sdk::Error(SIGLAB_E_BAD_CONFIG, std::string("config '") + key + "' must be a number");
    v = j.get<double>();
  }
  if (!(v >= lo && v <= hi))
    throw siglab::sdk::Error(SIGLAB_E_BAD_CONFIG, std::string("config '") + key + "' must be in [" +
                                                      std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

}  // namespace odekit
