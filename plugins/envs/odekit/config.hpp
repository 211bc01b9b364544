// odekit: reading a component's config. The host fills every default the schema declares; tests
// that create envs through the C table with "{}" get the same defaults from here.
#pragma once

#include <nlohmann/json.hpp>

#include <siglab/sdk/types.hpp>

#include <string>

namespace odekit {

template <class T>
T config_value(const nlohmann::json& config, const char* key, T fallback) {
  if (!config.is_object() || !config.contains(key)) return fallback;
  try {
    return config.at(key).get<T>();
  } catch (const std::exception& e) {
    throw siglab::sdk::Error(SIGLAB_E_BAD_CONFIG, std::string("config key '") + key + "': " + e.what());
  }
}

}  // namespace odekit
