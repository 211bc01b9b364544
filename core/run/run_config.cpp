#include <siglab/run/run_config.hpp>

#include <sstream>
#include <vector>

namespace siglab {
extern const char* const kRunConfigSchema;  // schemas/run-config.schema.json, embedded at build time
}

namespace siglab::run {

using nlohmann::json;

const json& run_config_schema() {
  static const json schema = json::parse(kRunConfigSchema);
  return schema;
}

// A --set value is JSON when it parses as JSON and a plain string otherwise (name=sac), but a
// number JSON cannot hold (1e400) is an error, not the string "1e400".
json override_value(const std::string& assignment, const std::string& text) {
  if (json::accept(text)) return parse_json_text(text, "--set " + assignment);
  try {
    (void)parse_json_text(text, "--set " + assignment);
  } catch (const ConfigError& e) {
    if (std::string(e.what()).find("out of range") != std::string::npos) throw;
  }
  return json(text);
}

void apply_override(json& config, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set " + assignment + ": expected key=value, e.g. trainer.total_timesteps=2000");
  // Every string siglab stores is JSON, and JSON is UTF-8: a stray byte is refused here, not when
  // the config is written out (found by the config fuzzer, tests/fuzz/regressions).
  try {
    (void)json(assignment).dump();
  } catch (const json::type_error& e) {
    std::string what = e.what();
    if (const auto cut = what.find("] "); cut != std::string::npos) what = what.substr(cut + 2);
    throw ConfigError("--set: not valid UTF-8 (" + what + ")");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  json value = override_value(assignment, text);
  json* node = &config;
  std::stringstream parts(key);
  std::string part, walked;
  std::vector<std::string> path;
  while (std::getline(parts, part, '.')) {
    if (part.empty()) throw ConfigError("--set " + assignment + ": empty key segment");
    path.push_back(part);
  }
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    walked += (walked.empty() ? "" : ".") + path[i];
    json& child = (*node)[path[i]];
    if (child.is_null()) child = json::object();
    if (!child.is_object())
      throw ConfigError("--set " + assignment + ": " + walked + " is a " + child.type_name() + ", not an object");
    node = &child;
  }
  (*node)[path.back()] = value;
}

RunConfig resolve_run_config(const json& raw) {
  RunConfig c;
  c.resolved = validate(run_config_schema(), raw, "");
  const json& r = c.resolved;
  c.experiment = r.at("experiment").get<std::string>();
  c.seed = r.at("seed").get<uint64_t>();
  c.env = {r.at("env").at("name").get<std::string>(), r.at("env").at("config")};
  c.algorithm = {r.at("algorithm").at("name").get<std::string>(), r.at("algorithm").at("config")};
  if (!r.at("generator").is_null())
    c.generator = ComponentChoice{r["generator"].at("name").get<std::string>(), r["generator"].at("config")};
  const json& t = r.at("trainer");
  TrainerConfig& tc = c.trainer;
  tc.total_timesteps = t.at("total_timesteps").get<int64_t>();
  tc.random_steps = t.at("random_steps").get<int64_t>();
  tc.learning_starts = t.at("learning_starts").get<int64_t>();
  tc.gamma = t.at("gamma").get<double>();
  tc.replay_capacity = t.at("replay_capacity").get<int64_t>();
  tc.imagined_capacity = t.at("imagined_capacity").get<int64_t>();
  tc.demo_episodes = t.at("demo_episodes").is_null() ? -1 : t.at("demo_episodes").get<int64_t>();
  tc.eval_every = t.at("eval_every").get<int64_t>();
  tc.eval_episodes = t.at("eval_episodes").get<int64_t>();
  tc.log_every = t.at("log_every").get<int64_t>();
  tc.checkpoint_every = t.value("checkpoint_every", int64_t{0});  // absent: see the schema
  tc.divergence_factor = t.value("divergence_factor", tc.divergence_factor);  // absent: as checkpoint_every
  tc.divergence_fails = t.value("divergence_fails", tc.divergence_fails);
  const json& s = t.at("schedule");
  tc.schedule = {s.at("mode").get<std::string>(), s.at("switch_at").get<int64_t>(), s.at("f_less").get<double>()};
  // Absent = off, and not filled in (like checkpoint_every), so existing run keys stay as they were.
  tc.schedule.switch_back_after = s.value("switch_back_after", int64_t{0});
  tc.schedule.switch_back_drop = s.value("switch_back_drop", 0.0);
  if (tc.schedule.mode == "adaptive" && !c.generator)
    throw ConfigError("trainer.schedule.mode: 'adaptive' follows the generator's switch, but no generator is set");
  if (tc.schedule.mode == "fixed" && tc.schedule.switch_at <= 0)
    throw ConfigError("trainer.schedule.switch_at: mode 'fixed' needs switch_at > 0");
  return c;
}

void resolve_component_config(RunConfig& config, const std::string& role, const json& schema) {
  ComponentChoice* choice = role == "env" ? &config.env : role == "algorithm" ? &config.algorithm
                                                                              : config.generator ? &*config.generator : nullptr;
  if (!choice) return;
  choice->config = validate(schema, choice->config, role + ".config");
  config.resolved[role]["config"] = choice->config;
}

}  // namespace siglab::run
