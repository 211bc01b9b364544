// The run config file: reading it, command-line overrides, and validation against
// schemas/run-config.schema.json (compiled in). Component configs are validated later, against
// the schemas their plugins declare, once the plugins are found.
#pragma once

#include <siglab/run/json_schema.hpp>
#include <siglab/run/json_text.hpp>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace siglab::run {

struct ScheduleConfig {
  std::string mode = "never";  // never | fixed | adaptive
  int64_t switch_at = 0;
  double f_less = 0.004;
  // The switch-back guard (any generator; both 0 = off, the default): back to full interaction
  // when switch_ready has read 0 for switch_back_after timesteps in a row, or when an evaluation
  // after the switch scores switch_back_drop below the success rate at the switch.
  int64_t switch_back_after = 0;
  double switch_back_drop = 0.0;
};

struct TrainerConfig {
  int64_t total_timesteps = 0;
  int64_t random_steps = 0;
  int64_t learning_starts = 0;
  double gamma = 0.99;
  int64_t replay_capacity = 0;
  int64_t imagined_capacity = 0;
  int64_t demo_episodes = 0;  // -1 until the session takes the task's default
  int64_t eval_every = 0;
  int64_t eval_episodes = 0;
  int64_t log_every = 0;
  int64_t checkpoint_every = 0;  // 0: only when a stop (a signal) ends the run early
  double divergence_factor = 10.0;  // see DivergenceWatch; 0 = off
  bool divergence_fails = false;    // a divergence event also fails the run
  ScheduleConfig schedule;
};

struct ComponentChoice {
  std::string name;
  nlohmann::json config;  // after resolve_component_config: complete, defaults filled
};

struct RunConfig {
  std::string experiment;
  uint64_t seed = 0;
  ComponentChoice env, algorithm;
  std::optional<ComponentChoice> generator;
  TrainerConfig trainer;
  nlohmann::json resolved;  // the whole config as stored with the run
};

// The host's own schema (schemas/run-config.schema.json).
const nlohmann::json& run_config_schema();

// Applies "dotted.key=value" to config; value is parsed as JSON, else taken as a string.
// Intermediate objects are created; ConfigError if the form is wrong or a path crosses a non-object.
void apply_override(nlohmann::json& config, const std::string& assignment);

// Validates the top level and fills the trainer's defaults.
RunConfig resolve_run_config(const nlohmann::json& raw);

// Validates one component's config against its plugin's schema, updates choice and resolved.
void resolve_component_config(RunConfig& config, const std::string& role, const nlohmann::json& schema);

}  // namespace siglab::run
