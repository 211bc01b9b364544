// What every ODE task must do at the C boundary: refuse bad input without harm, keep episodes
// reproducible per instance, truncate (never terminate) at the horizon, validate its config.
#include "env_harness.hpp"
#include "extraction.hpp"
#include "navigation.hpp"
#include "push.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <thread>

using siglab::envs::Extraction;
using siglab::envs::Navigation;
using siglab::envs::Push;
using siglab::test::CEnv;

TEMPLATE_TEST_CASE("an ODE task refuses bad actions and keeps working", "[ode][abi]", Navigation, Extraction, Push) {
  const auto* api = siglab::sdk::detail::env_table<TestType>();
  CEnv env(api), reference(api);
  REQUIRE(env.ok());
  REQUIRE(env.reset(5) == SIGLAB_OK);
  REQUIRE(reference.reset(5) == SIGLAB_OK);
  const uint32_t n = env.spec().act_dim;
  std::vector<float> good(n, 0.3f), longer(n + 1, 0.0f);

  CHECK(env.step(longer.data(), n + 1) == SIGLAB_E_INVALID_ARGUMENT);
  CHECK_THAT(env.last_error(), Catch::Contains("wrong length"));
  CHECK(env.step(good.data(), n - 1) == SIGLAB_E_INVALID_ARGUMENT);
  CHECK(env.step(nullptr, n) == SIGLAB_E_INVALID_ARGUMENT);
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity()}) {
    std::vector<float> a = good;
    a[n - 1] = bad;
    CHECK(env.step(a.data(), n) == SIGLAB_E_INVALID_ARGUMENT);
    CHECK_THAT(env.last_error(), Catch::Contains("NaN or Inf"));
  }
  std::vector<float> short_obs(env.spec().obs_dim - 1);
  siglab_step_result r{};
  r.struct_size = sizeof r;
  CHECK(api->step(env.handle(), good.data(), n, short_obs.data(), env.spec().obs_dim - 1, &r) ==
        SIGLAB_E_INVALID_ARGUMENT);

  // The refused calls left the episode untouched: it continues exactly like the reference.
  for (int t = 0; t < 3; ++t) {
    REQUIRE(env.step(good.data(), n) == SIGLAB_OK);
    REQUIRE(reference.step(good.data(), n) == SIGLAB_OK);
    CHECK(env.obs == reference.obs);
  }
}

TEMPLATE_TEST_CASE("an ODE task steps only inside an episode", "[ode][abi]", Navigation, Extraction, Push) {
  CEnv env(siglab::sdk::detail::env_table<TestType>(), R"({"horizon": 2})");
  REQUIRE(env.ok());
  CHECK(env.step() == SIGLAB_E_BAD_STATE);
  CHECK(env.demo() == SIGLAB_E_BAD_STATE);
  REQUIRE(env.reset(1) == SIGLAB_OK);
  std::fill(env.act.begin(), env.act.end(), 0.0f);
  REQUIRE(env.step() == SIGLAB_OK);
  CHECK_FALSE(env.ended());
  REQUIRE(env.step() == SIGLAB_OK);
  // A timeout is truncated, not terminated: the bootstrap mask stays 1.
  CHECK(env.result.truncated == 1);
  CHECK(env.result.terminated == 0);
  CHECK(env.result.success == 0);
  CHECK(env.step() == SIGLAB_E_BAD_STATE);
  CHECK_THAT(env.last_error(), Catch::Contains("ended"));
  REQUIRE(env.reset(2) == SIGLAB_OK);
  CHECK(env.step() == SIGLAB_OK);
}

TEMPLATE_TEST_CASE("an ODE task is reproducible per instance", "[ode][determinism]", Navigation, Extraction, Push) {
  const auto* api = siglab::sdk::detail::env_table<TestType>();
  constexpr int kSteps = 60;
  CEnv a(api), b(api);
  const uint64_t alone_a = siglab::test::trajectory_hash(a, 11, kSteps);
  const uint64_t alone_b = siglab::test::trajectory_hash(b, 12, kSteps);
  CHECK(alone_a != alone_b);
  CHECK(siglab::test::trajectory_hash(a, 11, kSteps) == alone_a);

  SECTION("two instances stepped alternately match each run alone") {
    CEnv x(api), y(api);
    siglab::sdk::Rng rx(11 * 7919 + 1), ry(12 * 7919 + 1);
    uint64_t hx = 0xcbf29ce484222325ull, hy = hx, sx = 11, sy = 12;
    REQUIRE(x.reset(sx) == SIGLAB_OK);
    REQUIRE(y.reset(sy) == SIGLAB_OK);
    hx = siglab::test::fnv1a(x.obs.data(), x.obs.size() * 4, hx);
    hy = siglab::test::fnv1a(y.obs.data(), y.obs.size() * 4, hy);
    for (int t = 0; t < kSteps; ++t) {
      for (auto [env, rng, h, s] : {std::tie(x, rx, hx, sx), std::tie(y, ry, hy, sy)}) {
        env.random_action(rng);
        REQUIRE(env.step() == SIGLAB_OK);
        h = siglab::test::fnv1a(env.obs.data(), env.obs.size() * 4, h);
        h = siglab::test::fnv1a(&env.result.reward, 4, h);
        if (env.ended()) REQUIRE(env.reset(++s) == SIGLAB_OK);
      }
    }
    CHECK(hx == alone_a);
    CHECK(hy == alone_b);
  }

  SECTION("two instances stepped concurrently in two threads match each run alone") {
    uint64_t hx = 0, hy = 0;
    std::thread tx([&] {
      CEnv x(api);
      hx = siglab::test::trajectory_hash(x, 11, kSteps);
    });
    std::thread ty([&] {
      CEnv y(api);
      hy = siglab::test::trajectory_hash(y, 12, kSteps);
    });
    tx.join();
    ty.join();
    CHECK(hx == alone_a);
    CHECK(hy == alone_b);
  }
}

TEMPLATE_TEST_CASE("an ODE task validates its config and publishes its schema", "[ode][config]", Navigation,
                   Extraction, Push) {
  const auto* api = siglab::sdk::detail::env_table<TestType>();
  CEnv zero(api, R"({"horizon": 0})");
  CHECK(zero.create_status() == SIGLAB_E_BAD_CONFIG);
  CHECK_THAT(zero.create_error(), Catch::Contains("horizon"));
  CEnv negative(api, R"({"horizon": -5})");
  CHECK(negative.create_status() == SIGLAB_E_BAD_CONFIG);
  CEnv wrong_type(api, R"({"horizon": "long"})");
  CHECK(wrong_type.create_status() == SIGLAB_E_BAD_CONFIG);
  CEnv fractional(api, R"({"horizon": 2.5})");
  CHECK(fractional.create_status() == SIGLAB_E_BAD_CONFIG);

  const auto schema = nlohmann::json::parse(TestType::config_schema);
  CHECK(schema.at("type") == "object");
  CHECK(schema.at("additionalProperties") == false);
  for (const auto& [key, property] : schema.at("properties").items()) {
    INFO(key);
    CHECK(property.contains("default"));
    CHECK(property.contains("description"));
  }
  // The schema's defaults are the defaults the code uses.
  CEnv defaults(api), explicit_defaults(api, [&] {
    nlohmann::json c = nlohmann::json::object();
    for (const auto& [key, property] : schema.at("properties").items()) c[key] = property.at("default");
    return c.dump();
  }());
  REQUIRE(explicit_defaults.ok());
  CHECK(siglab::test::trajectory_hash(defaults, 3, 20) == siglab::test::trajectory_hash(explicit_defaults, 3, 20));
}

TEMPLATE_TEST_CASE("an ODE task's demonstrator gives finite actions within the bounds", "[ode][demo]", Navigation,
                   Extraction, Push) {
  CEnv env(siglab::sdk::detail::env_table<TestType>());
  REQUIRE(env.spec().has_demonstrator == 1);
  REQUIRE(env.reset(9) == SIGLAB_OK);
  for (int t = 0; t < 10 && !env.ended(); ++t) {
    REQUIRE(env.demo() == SIGLAB_OK);
    for (uint32_t i = 0; i < env.spec().act_dim; ++i) {
      CHECK(std::isfinite(env.act[i]));
      CHECK(env.act[i] >= env.spec().act_low[i]);
      CHECK(env.act[i] <= env.spec().act_high[i]);
    }
    REQUIRE(env.step() == SIGLAB_OK);
  }
}

TEMPLATE_TEST_CASE("an ODE task's checkpoint continues bit for bit, in the same or a fresh instance",
                   "[ode][state]", Navigation, Extraction, Push) {
  const auto* api = siglab::sdk::detail::env_table<TestType>();
  CEnv env(api), fresh(api);
  siglab::sdk::Rng rng(77);
  REQUIRE(env.reset(31) == SIGLAB_OK);
  for (int t = 0; t < 7; ++t) {
    env.random_action(rng);
    REQUIRE(env.step() == SIGLAB_OK);
  }
  size_t needed = 0;
  REQUIRE(api->save_state(env.handle(), nullptr, 0, &needed) == SIGLAB_E_BUFFER_TOO_SMALL);
  std::vector<uint8_t> state(needed);
  REQUIRE(api->save_state(env.handle(), state.data(), state.size(), &needed) == SIGLAB_OK);

  std::vector<std::vector<float>> actions, observations, demo_actions;
  for (int t = 0; t < 8 && !env.ended(); ++t) {
    REQUIRE(env.demo() == SIGLAB_OK);
    demo_actions.push_back(env.act);
    env.random_action(rng);
    actions.push_back(env.act);
    REQUIRE(env.step() == SIGLAB_OK);
    observations.push_back(env.obs);
  }
  REQUIRE(!actions.empty());
  for (CEnv* target : {&env, &fresh}) {
    REQUIRE(api->load_state(target->handle(), state.data(), state.size()) == SIGLAB_OK);
    for (size_t t = 0; t < actions.size(); ++t) {
      REQUIRE(target->demo() == SIGLAB_OK);  // the demonstrator's RNG draws continue too
      CHECK(target->act == demo_actions[t]);
      REQUIRE(target->step(actions[t].data(), target->spec().act_dim) == SIGLAB_OK);
      CHECK(target->obs == observations[t]);
    }
  }
  CHECK(api->load_state(env.handle(), state.data(), state.size() - 1) == SIGLAB_E_INVALID_ARGUMENT);
  std::vector<uint8_t> garbage(state.size(), 0xab);
  CHECK(api->load_state(env.handle(), garbage.data(), garbage.size()) == SIGLAB_E_INVALID_ARGUMENT);
}

TEMPLATE_TEST_CASE("observations stay inside the bounds the spec declares", "[ode][abi][bounds]", Navigation,
                   Extraction, Push) {
  CEnv env(siglab::sdk::detail::env_table<TestType>());
  REQUIRE(env.ok());
  REQUIRE(env.spec().obs_low != nullptr);
  // Every entry is bounded: a model's imagined states (SIG, MBPO) are clamped to these.
  CHECK(siglab::test::first_unbounded_entry(env.spec()) == -1);
  CHECK(siglab::test::obs_bounds_violation(env, 30, false) == "");
  CHECK(siglab::test::obs_bounds_violation(env, 3, true) == "");
}
