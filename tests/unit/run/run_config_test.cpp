// The run config: overrides, the host's schema, and the cross-field rules.
#include <catch2/catch.hpp>

#include <siglab/run/run_config.hpp>

using nlohmann::json;
using namespace siglab::run;

namespace {
json minimal() { return json::parse(R"({"env": {"name": "pendulum"}, "algorithm": {"name": "random"}})"); }
std::string error_of(const json& raw) {
  try {
    resolve_run_config(raw);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("a minimal config gets every trainer default", "[config]") {
  const RunConfig c = resolve_run_config(minimal());
  CHECK(c.experiment == "default");
  CHECK(c.seed == 1);
  CHECK(!c.generator);
  CHECK(c.trainer.total_timesteps == 10000);
  CHECK(c.trainer.schedule.mode == "never");
  CHECK(c.resolved["trainer"]["gamma"] == 0.99);
  CHECK(c.resolved["env"]["config"] == json::object());
}

TEST_CASE("overrides with --set reach nested keys and parse JSON values", "[config]") {
  json raw = minimal();
  apply_override(raw, "trainer.total_timesteps=2000");
  apply_override(raw, "algorithm.config.hidden=[64,64]");
  apply_override(raw, "experiment=abl ation");
  CHECK(raw["trainer"]["total_timesteps"] == 2000);
  CHECK(raw["algorithm"]["config"]["hidden"] == json::array({64, 64}));
  CHECK(raw["experiment"] == "abl ation");
  CHECK_THROWS_WITH(apply_override(raw, "novalue"), Catch::Contains("expected key=value"));
  CHECK_THROWS_WITH(apply_override(raw, "experiment.x=1"), Catch::Contains("experiment is a string, not an object"));
}

TEST_CASE("the host's schema rejects what it does not know, naming the key", "[config]") {
  json raw = minimal();
  raw["trainer"]["total_timestep"] = 5;
  CHECK(error_of(raw).rfind("trainer.total_timestep: unknown key", 0) == 0);
  raw = minimal();
  raw["trainer"]["schedule"]["mode"] = "sometimes";
  CHECK(error_of(raw) == "trainer.schedule.mode: \"sometimes\" is not one of [\"never\",\"fixed\",\"adaptive\"]");
  raw = minimal();
  raw.erase("env");
  CHECK(error_of(raw) == "env: required key is missing");
}

TEST_CASE("schedule rules: adaptive needs a generator, fixed needs a switch time", "[config]") {
  json raw = minimal();
  raw["trainer"]["schedule"]["mode"] = "adaptive";
  CHECK(error_of(raw).find("no generator is set") != std::string::npos);
  raw["trainer"]["schedule"]["mode"] = "fixed";
  CHECK(error_of(raw).find("needs switch_at > 0") != std::string::npos);
  raw["trainer"]["schedule"]["switch_at"] = 100;
  CHECK(error_of(raw) == "(no error)");
}

TEST_CASE("a missing or malformed file is named", "[config]") {
  CHECK_THROWS_WITH(load_json_file("/nonexistent/x.json"), "/nonexistent/x.json: cannot open config file: no such file");
}
