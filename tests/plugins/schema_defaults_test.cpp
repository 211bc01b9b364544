// Each plugin's schema is the one source of its defaults: every built-in plugin is built directly
// (no host to fill defaults in) from an empty config, and every value its ConfigReader resolved
// is compared with its schema's default (a key without one is optional and must stay unresolved).
// A key the schema declares but the plugin never reads, a
// key read that the schema does not declare, or a value that differs from the default fails.
#include <catch2/catch.hpp>

#include "cql.hpp"
#include "door.hpp"
#include "extraction.hpp"
#include "gqe.hpp"
#include "lift.hpp"
#include "mbpo.hpp"
#include "navigation.hpp"
#include "oefd.hpp"
#include "push.hpp"
#include "sac.hpp"
#include "sig.hpp"
#include "td3.hpp"

#include <siglab/sdk/config.hpp>

#include <map>
#include <string>

namespace {

using Resolved = std::map<std::string, nlohmann::json>;

void observe(void* context, const std::string&, const char* key, const nlohmann::json& value) {
  (*static_cast<Resolved*>(context))[key] = value;
}

// Builds T from "{}" (and the spec, for algorithms and generators) and returns what it read.
template <class T>
Resolved resolved_from_empty_config(const siglab::sdk::EnvSpec* spec) {
  Resolved seen;
  siglab::sdk::detail::config_observer = observe;
  siglab::sdk::detail::config_observer_context = &seen;
  siglab_env_spec view{};
  if (spec) view = spec->view();
  siglab_create_args args{};
  args.struct_size = sizeof args;
  args.config_json = "{}";
  args.seed = 1;
  args.env_spec = spec ? &view : nullptr;
  try {
    T instance{siglab::sdk::Context(args)};
  } catch (...) {
    siglab::sdk::detail::config_observer = nullptr;
    throw;
  }
  siglab::sdk::detail::config_observer = nullptr;
  return seen;
}

template <class T>
void check_defaults(const siglab::sdk::EnvSpec* spec = nullptr) {
  INFO(T::name);
  const Resolved seen = resolved_from_empty_config<T>(spec);
  const nlohmann::json schema = nlohmann::json::parse(T::config_schema);
  const nlohmann::json& properties = schema.at("properties");
  REQUIRE_FALSE(properties.empty());
  for (const auto& [key, property] : properties.items()) {
    INFO(key);
    if (!property.contains("default")) {  // optional (SAC's target_entropy): nothing resolved
      CHECK(seen.count(key) == 0);
      continue;
    }
    REQUIRE(seen.count(key) == 1);  // declared and read
    CHECK(seen.at(key) == property.at("default"));
  }
  for (const auto& [key, value] : seen) {
    INFO(key);
    CHECK(properties.contains(key));
  }
}

siglab::sdk::EnvSpec task_spec() {
  siglab::sdk::EnvSpec s;
  s.obs_dim = 3;
  s.act_dim = 2;
  s.horizon = 20;
  s.act_low.assign(2, -1.0f);
  s.act_high.assign(2, 1.0f);
  s.reward_levels = {-1.0f, 0.0f};
  s.level_terminal = {0, 1};
  s.level_success = {0, 1};
  return s;
}

}  // namespace

TEST_CASE("every built-in env built from {} reads exactly its schema's defaults", "[plugins][config]") {
  check_defaults<siglab::envs::Navigation>();
  check_defaults<siglab::envs::Extraction>();
  check_defaults<siglab::envs::Push>();
  check_defaults<siglab::envs::Lift>();
  check_defaults<siglab::envs::Door>();
}

TEST_CASE("every built-in algorithm and generator built from {} read exactly their schemas' defaults", "[plugins][config]") {
  const siglab::sdk::EnvSpec spec = task_spec();
  check_defaults<siglab::algorithms::Sac>(&spec);
  check_defaults<siglab::algorithms::Td3>(&spec);
  check_defaults<siglab::algorithms::Gqe>(&spec);
  check_defaults<siglab::algorithms::Cql>(&spec);
  check_defaults<siglab::algorithms::Oefd>(&spec);
  check_defaults<siglab::sig::Sig>(&spec);
  check_defaults<siglab::mbpo::Mbpo>(&spec);
}

TEST_CASE("what the defaults turn into is what the schema says: horizons, control_dt, batch sizes", "[plugins][config]") {
  siglab_create_args args{};
  args.struct_size = sizeof args;
  args.config_json = "{}";
  const siglab::sdk::Context env_ctx(args);
  CHECK(siglab::envs::Push(env_ctx).spec().horizon == 150);  // Push patches the table-top default
  CHECK(siglab::envs::Extraction(env_ctx).spec().horizon == 50);
  CHECK(siglab::envs::Extraction(env_ctx).spec().control_dt == Approx(20 * 0.005));
  CHECK(siglab::envs::Lift(env_ctx).spec().control_dt == Approx(10 * 0.005));
  CHECK(siglab::envs::Navigation(env_ctx).spec().horizon == 100);
  const siglab::sdk::EnvSpec spec = task_spec();
  const siglab_env_spec view = spec.view();
  args.env_spec = &view;
  const siglab::sdk::Context ctx(args);
  CHECK(siglab::algorithms::Sac(ctx).info().batch_size == 256);
  CHECK(siglab::algorithms::Cql(ctx).info().batch_size == 1024);  // CQL patches SAC's default
  CHECK(siglab::algorithms::Gqe(ctx).info().seq_len == 16);
  CHECK(siglab::algorithms::Oefd(ctx).info().demo_batch_size == 128);
}

TEST_CASE("ConfigReader: schema defaults, bounds, unknown and undeclared keys, a schema without properties",
          "[sdk][config]") {
  using siglab::sdk::ConfigReader;
  using siglab::sdk::Error;
  const char* schema = R"({"properties": {"n": {"type": "integer", "default": 3, "minimum": 1, "maximum": 9},
                                          "x": {"type": "number"}}})";
  const nlohmann::json empty = nlohmann::json::object();
  const ConfigReader r(empty, "demo", schema);
  CHECK(r.get<int>("n") == 3);
  CHECK_FALSE(r.get_optional<double>("x").has_value());
  CHECK_THROWS_WITH(r.get<double>("x"), Catch::Contains("x is required"));
  CHECK_THROWS_WITH(r.get<int>("m"), Catch::Contains("does not declare"));
  for (const char* bad : {R"({"n": 0})", R"({"n": 10})", R"({"n": 2.5})", R"({"n": "3"})", R"({"k": 1})"}) {
    INFO(bad);
    const nlohmann::json config = nlohmann::json::parse(bad);
    CHECK_THROWS_AS(ConfigReader(config, "demo", schema).get<int>("n"), Error);
  }
  const nlohmann::json nine = {{"n", 9}};
  CHECK(ConfigReader(nine, "demo", schema).get<int>("n") == 9);
  // No "properties": a plugin without settings takes {} and refuses any key, naming it.
  CHECK_NOTHROW(ConfigReader(empty, "bare", R"({"type": "object"})"));
  const nlohmann::json one = {{"k", 1}};
  CHECK_THROWS_WITH(ConfigReader(one, "bare", R"({"type": "object"})"), Catch::Contains("bare config: unknown key \"k\""));
  CHECK_THROWS_WITH(ConfigReader(empty, "broken", "{"), Catch::Contains("broken config schema is not JSON"));
}
