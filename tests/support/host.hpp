// Test helpers for running the siglab executable.
#pragma once

#include "process.hpp"

#include <string>
#include <vector>

namespace siglab::test {

inline const std::string kHost = SIGLAB_TEST_HOST_EXE;
inline const std::string kSource = SIGLAB_TEST_SOURCE_DIR;

// siglab <args...> (the built host)
inline Result run_siglab(std::vector<std::string> args) {
  args.insert(args.begin(), kHost);
  return run(args);
}

// siglab <args...> started in the background (spawn); wait_exit(pid) collects it.
inline int start_siglab(std::vector<std::string> args) {
  args.insert(args.begin(), kHost);
  return spawn(args);
}

// A short Pendulum + random config into dir, returning its path.
inline std::string write_config(const TempDir& dir, const std::string& json, const std::string& name = "run.json") {
  write_file(dir.file(name), json);
  return dir.file(name);
}

inline const char* kShortRun = R"({
  "experiment": "e2e", "seed": 3,
  "env": {"name": "pendulum"}, "algorithm": {"name": "random"},
  "trainer": {"total_timesteps": 3000, "eval_every": 1000, "eval_episodes": 2, "log_every": 500}
})";

}  // namespace siglab::test
