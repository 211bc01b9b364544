// Test helper: a small experiment database with known values, written through the same
// RunWriter the trainer uses, so the views compute everything the report shows.
#pragma once

#include <siglab/db/experiment_db.hpp>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace siglab::test {

struct SyntheticRun {
  std::string experiment = "syn", algorithm = "sac", env = "lift", generator = "none", switch_mode = "never";
  int64_t seed = 1;
  int avm = -1;                      // generator.config.avm: -1 = no generator
  int mcac = -1;                     // algorithm.config.mcac: -1 = not in the config
  std::string rim{};                 // generator.config.rim: "" = not in the config
  std::vector<double> success{};     // eval rounds at t = 100, 200, ...; 4 episodes each
  int64_t final_env_steps = 500;
  std::optional<int64_t> switch_at{};  // timestep of the 'switch' event
  db::RunStatus status = db::RunStatus::Finished;
  std::string failure_reason{};
  bool losses = false;               // log L_ssg, mu_t, sigma_t every 100 timesteps
  bool plugin_names = false;         // the SIG plugin's spelling: sig/l_ssg, sig/mu, sig/sigma, use_avm
};

// Episode returns of round i are -100 + 10 i + seed + {-3, -1, 1, 3}: mean -100 + 10 i + seed.
inline int64_t write_run(db::Database& db, const SyntheticRun& s) {
  db::RunInfo info;
  info.experiment = s.experiment;
  info.algorithm = s.algorithm;
  info.env = s.env;
  info.generator = s.generator;
  info.switch_mode = s.switch_mode;
  info.seed = static_cast<uint64_t>(s.seed);
  const std::string generator =
      s.generator == "none" ? "null"
                            : R"({"name":")" + s.generator + R"(","config":{"eps":0.7,"tau":0.1,")" +
                                  (s.plugin_names ? "use_avm" : "avm") + "\":" +
                                  (s.avm == 0 ? "false" : "true") +
                                  (s.rim.empty() ? std::string() : R"(,"rim":")" + s.rim + "\"") + "}}";
  const std::string mcac = s.mcac < 0 ? std::string() : std::string(R"(,"mcac":)") + (s.mcac ? "true" : "false");
  info.config_json = R"({"experiment":")" + s.experiment + R"(","seed":)" + std::to_string(s.seed) +
                     R"(,"env":{"name":")" + s.env + R"("},"algorithm":{"name":")" + s.algorithm +
                     R"(","config":{"lr":0.001)" + mcac + R"(}},"generator":)" + generator +
                     R"(,"trainer":{"total_timesteps":500,"schedule":{"mode":")" + s.switch_mode + R"("}}})";
  info.plugins_json = "[]";
  info.total_timesteps = 500;
  db::RunWriter w(db, info);
  for (size_t i = 0; i < s.success.size(); ++i) {
    const int64_t t = 100 * static_cast<int64_t>(i + 1);
    const int64_t steps = s.switch_at && t > *s.switch_at ? *s.switch_at : t;
    const int n_success = static_cast<int>(std::lround(s.success[i] * 4));
    const double base = -100.0 + 10.0 * static_cast<double>(i) + static_cast<double>(s.seed);
    for (int e = 0; e < 4; ++e) w.episode(t, steps, db::EpisodeKind::Eval, base - 3 + 2 * e, 50, e < n_success);
    if (s.switch_at && *s.switch_at > t - 100 && *s.switch_at <= t)
      w.event(*s.switch_at, *s.switch_at, "switch", R"({"mode":"test"})");
    if (s.losses) {
      const double l = 1.0 - 0.15 * static_cast<double>(i) + 0.1 * static_cast<double>(s.seed - 1);
      w.scalar(t, steps, s.plugin_names ? "sig/l_ssg" : "L_ssg", l);
      w.scalar(t, steps, s.plugin_names ? "sig/mu" : "mu_t", l + 0.05);
      w.scalar(t, steps, s.plugin_names ? "sig/sigma" : "sigma_t", 0.3 / static_cast<double>(i + 1));
    }
    w.flush(steps);
  }
  w.timing(500, "env", 1.0);
  if (s.generator != "none") w.timing(500, "generator_train", 2.0), w.timing(500, "imagine", 0.5);
  w.timing(500, "update", 3.0);
  w.timing(500, "eval", 0.5);
  w.finish(s.status, s.failure_reason, s.final_env_steps);
  return w.run_id();
}

// The grid the report tests check, with the numbers worked out by hand:
//   lift (threshold 0.8): baselines (seeds 1, 2) reach it, kappa0 = 500. SIG adaptive with AVM
//   (300, 250 env steps) and without AVM (350): kappa1 = 300, delta = 40%. SIG fixed: 400, 20%.
//   door (threshold 0.5): the baseline never reaches it (delta N/A); SIG adaptive does with 200.
//   Plus a failed SIG run and a baseline left 'running' with a stale heartbeat.
inline void write_grid(db::Database& db) {
  db.exec("INSERT INTO task_thresholds(env, success_threshold) VALUES ('door', 0.5)");
  write_run(db, {.seed = 1, .success = {0, 0.5, 0.75, 1, 1}});
  write_run(db, {.seed = 2, .success = {0, 0.25, 0.5, 0.75, 1}});
  write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = 1, .avm = 1, .success = {0.5, 1, 1, 1, 1},
                 .final_env_steps = 300, .switch_at = 200, .losses = true});
  write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = 2, .avm = 1,
                 .success = {0, 0.5, 0.75, 1, 1}, .final_env_steps = 250, .switch_at = 300, .losses = true});
  write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = 1, .avm = 0,
                 .success = {0, 0.25, 0.5, 1, 1}, .final_env_steps = 350, .switch_at = 250});
  write_run(db, {.generator = "sig", .switch_mode = "fixed", .seed = 1, .avm = 1, .success = {0, 0, 0.5, 1, 1},
                 .final_env_steps = 400, .switch_at = 250});
  write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = 3, .avm = 1, .success = {1},
                 .final_env_steps = 100, .status = db::RunStatus::Failed, .failure_reason = "NaN in <L_ssg> & co"});
  const int64_t stale = write_run(db, {.seed = 3, .success = {0, 0}});
  db.exec("UPDATE runs SET status = 'running', finished_at = NULL, heartbeat_at = heartbeat_at - 3600 "
          "WHERE run_id = " + std::to_string(stale));
  write_run(db, {.env = "door", .seed = 1, .success = {0, 0.25, 0.25, 0.25, 0.25}});
  write_run(db, {.env = "door", .generator = "sig", .switch_mode = "adaptive", .seed = 1, .avm = 1,
                 .success = {0.25, 0.5, 1, 1, 1}, .final_env_steps = 200, .switch_at = 150});
}

}  // namespace siglab::test
