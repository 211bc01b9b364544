// Helpers for the sweep e2e tests: a small grid on the fast built-in plugins, manifest reading.
#pragma once

#include "host.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

namespace siglab::test {

inline const std::string kFailingPlugins = std::string(SIGLAB_TEST_FIXTURE_DIR) + "/failing";

// A sweep file over pendulum (+ the given axes), each run `steps` timesteps (~0.1 s per 3000).
inline std::string write_sweep(const TempDir& dir, const nlohmann::json& axes, int steps = 2000,
                               const std::string& name = "grid.sweep.json") {
  const nlohmann::json sweep = {
      {"experiment", "sweep-e2e"},
      {"base", {{"env", {{"name", "pendulum"}}}, {"algorithm", {{"name", "random"}}},
                {"trainer", {{"total_timesteps", steps}, {"eval_every", 1000}, {"eval_episodes", 2},
                             {"log_every", 500}}}}},
      {"axes", axes}};
  write_file(dir.file(name), sweep.dump(2));
  return dir.file(name);
}

// The keys of a manifest, in cell order.
inline std::vector<std::string> manifest_keys(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> keys;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) keys.push_back(nlohmann::json::parse(line).at("key").get<std::string>());
  return keys;
}

}  // namespace siglab::test
