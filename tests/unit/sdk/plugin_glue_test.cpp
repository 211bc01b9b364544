// The SDK's C glue: exceptions become statuses and messages, structs are written no further than
// the caller's struct_size, bad actions are refused before the env sees them.
#include <catch2/catch.hpp>

#include <siglab/sdk/plugin.hpp>

#include <cmath>
#include <cstddef>
#include <limits>

namespace {

class CountingEnv final : public siglab::sdk::Env {
 public:
  static constexpr const char* name = "counting";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description = "test env";
  static constexpr const char* config_schema = "{}";
  explicit CountingEnv(const siglab::sdk::Context& ctx) {
    if (ctx.config().value("explode", false)) throw std::runtime_error("asked to explode");
  }
  siglab::sdk::EnvSpec spec() const override {
    siglab::sdk::EnvSpec s;
    s.obs_dim = 2;
    s.act_dim = 1;
    s.horizon = 5;
    s.act_low = {-1};
    s.act_high = {1};
    s.reward_levels = {-1, 0};
    s.level_terminal = {0, 1};
    s.level_success = {0, 1};
    return s;
  }
  void reset(uint64_t, std::span<float> obs) override {
    steps = 0;
    obs[0] = obs[1] = 0;
  }
  siglab::sdk::StepResult step(std::span<const float> a, std::span<float> obs) override {
    if (a[0] > 0.9f) throw siglab::sdk::Error(SIGLAB_E_BAD_STATE, "too far");
    ++steps;
    obs[0] = float(steps);
    obs[1] = a[0];
    siglab::sdk::StepResult r;
    r.reward = -1;
    r.truncated = steps >= 5;
    return r;
  }
  int steps = 0;
};

struct Created {
  const siglab_env_api* api = siglab::sdk::detail::env_table<CountingEnv>();
  siglab_instance* h = nullptr;
  explicit Created(const char* config = "{}") {
    char err[128] = {0};
    siglab_create_args args{};
    args.struct_size = sizeof(args);
    args.abi_version = SIGLAB_ABI_VERSION;
    args.config_json = config;
    args.error = err;
    args.error_capacity = sizeof err;
    status = api->create(&args, &h);
    error = err;
  }
  ~Created() { api->destroy(h); }
  siglab_status status;
  std::string error;
};

}  // namespace

TEST_CASE("a constructor's exception becomes a status and the create error text", "[sdk]") {
  Created c(R"({"explode": true})");
  CHECK(c.status == SIGLAB_E_INTERNAL);
  CHECK(c.error == "asked to explode");
  CHECK(c.h == nullptr);
}

TEST_CASE("sdk::Error keeps its status, last_error holds the message, the env keeps working", "[sdk]") {
  Created c;
  REQUIRE(c.status == SIGLAB_OK);
  float obs[2], act[1] = {0.95f};
  siglab_step_result r{};
  r.struct_size = sizeof r;
  REQUIRE(c.api->reset(c.h, 1, obs, 2) == SIGLAB_OK);
  CHECK(c.api->step(c.h, act, 1, obs, 2, &r) == SIGLAB_E_BAD_STATE);
  CHECK(std::string(c.api->last_error(c.h)) == "too far");
  act[0] = 0.1f;
  CHECK(c.api->step(c.h, act, 1, obs, 2, &r) == SIGLAB_OK);
  CHECK(obs[0] == 1.0f);
}

TEST_CASE("a wrong action length or a NaN/Inf action is refused before the env sees it", "[sdk]") {
  Created c;
  float obs[2], act[2] = {0.0f, 0.0f};
  siglab_step_result r{};
  r.struct_size = sizeof r;
  REQUIRE(c.api->reset(c.h, 1, obs, 2) == SIGLAB_OK);
  CHECK(c.api->step(c.h, act, 2, obs, 2, &r) == SIGLAB_E_INVALID_ARGUMENT);
  CHECK(std::string(c.api->last_error(c.h)).find("wrong length") != std::string::npos);
  act[0] = std::numeric_limits<float>::quiet_NaN();
  CHECK(c.api->step(c.h, act, 1, obs, 2, &r) == SIGLAB_E_INVALID_ARGUMENT);
  act[0] = std::numeric_limits<float>::infinity();
  CHECK(c.api->step(c.h, act, 1, obs, 2, &r) == SIGLAB_E_INVALID_ARGUMENT);
  CHECK(std::string(c.api->last_error(c.h)).find("NaN or Inf") != std::string::npos);
  auto* self = siglab::sdk::detail::self_of<siglab::sdk::Env>(c.h);
  CHECK(static_cast<CountingEnv*>(self->object.get())->steps == 0);
}

TEST_CASE("get_spec writes no further than the caller's struct_size", "[sdk]") {
  Created c;
  // A caller from an older ABI knows only the first fields; the rest of its memory is untouched.
  struct {
    siglab_env_spec spec;
    uint8_t guard[8];
  } old{};
  std::memset(&old, 0xAB, sizeof old);
  old.spec.struct_size = offsetof(siglab_env_spec, act_low);
  REQUIRE(c.api->get_spec(c.h, &old.spec) == SIGLAB_OK);
  CHECK(old.spec.obs_dim == 2);
  CHECK(old.spec.horizon == 5);
  const auto* bytes = reinterpret_cast<const uint8_t*>(&old.spec) + offsetof(siglab_env_spec, act_low);
  CHECK(bytes[0] == 0xAB);
  CHECK(old.spec.struct_size == offsetof(siglab_env_spec, act_low));

  siglab_env_spec full{};
  full.struct_size = sizeof full;
  REQUIRE(c.api->get_spec(c.h, &full) == SIGLAB_OK);
  REQUIRE(full.reward_level_count == 2);
  CHECK(full.reward_levels[1] == 0.0f);
  CHECK(full.level_terminal[1] == 1);
}

TEST_CASE("state save reports SIGLAB_E_UNSUPPORTED by default and demo_act likewise", "[sdk]") {
  Created c;
  size_t needed = 0;
  CHECK(c.api->save_state(c.h, nullptr, 0, &needed) == SIGLAB_E_UNSUPPORTED);
  float act[1];
  CHECK(c.api->demo_act(c.h, act, 1) == SIGLAB_E_UNSUPPORTED);
}

TEST_CASE("write_state follows the two-call idiom", "[sdk]") {
  std::vector<uint8_t> bytes = {1, 2, 3};
  size_t needed = 0;
  CHECK(siglab::sdk::write_state(bytes, nullptr, 0, &needed) == SIGLAB_E_BUFFER_TOO_SMALL);
  CHECK(needed == 3);
  uint8_t out[3];
  CHECK(siglab::sdk::write_state(bytes, out, sizeof out, &needed) == SIGLAB_OK);
  CHECK(out[2] == 3);
}

TEST_CASE("the descriptor answers every host, with its own ABI version, and lists its components", "[sdk]") {
  using siglab::sdk::detail::descriptor;
  // Another major gets the descriptor too: the host refuses it with the upgrade/rebuild hint.
  const auto* future = descriptor<CountingEnv>("lib", "1.0.0", (2u << 16));
  REQUIRE(future != nullptr);
  CHECK(future->abi_version == SIGLAB_ABI_VERSION);
  const auto* d = descriptor<CountingEnv>("lib", "1.0.0", SIGLAB_ABI_VERSION);
  REQUIRE(d != nullptr);
  REQUIRE(d->component_count == 1);
  CHECK(std::string(d->components[0]->name) == "counting");
  CHECK(d->components[0]->kind == SIGLAB_KIND_ENV);
}

TEST_CASE("an env spec from an ABI 1.0 peer has no demo count, a 1.1 one keeps it", "[sdk][abi]") {
  siglab::sdk::EnvSpec spec;
  spec.obs_dim = 2;
  spec.act_dim = 1;
  spec.horizon = 10;
  spec.act_low = {-1.0f};
  spec.act_high = {1.0f};
  spec.demo_episodes = 50;
  siglab_env_spec view = spec.view();
  CHECK(siglab::sdk::EnvSpec::from_view(view).demo_episodes == 50);
  // A 1.0 struct ends after control_dt: the field is not read even if the memory holds a value.
  view.struct_size = static_cast<uint32_t>(offsetof(siglab_env_spec, control_dt) + sizeof(double));
  const siglab::sdk::EnvSpec old = siglab::sdk::EnvSpec::from_view(view);
  CHECK(old.demo_episodes == 0);
  CHECK(old.obs_dim == 2);
}

TEST_CASE("an env spec from an ABI 1.1 peer has no observation bounds, a 1.2 one keeps them", "[sdk][abi]") {
  siglab::sdk::EnvSpec spec;
  spec.obs_dim = 3;
  spec.act_dim = 1;
  spec.act_low = {-1.0f};
  spec.act_high = {1.0f};
  spec.bound_obs(1, 2, -1.0f, 1.0f);
  REQUIRE(spec.has_obs_bounds());
  CHECK(spec.obs_low[0] == -std::numeric_limits<float>::infinity());
  CHECK(spec.obs_high[2] == 1.0f);
  CHECK_THROWS(spec.bound_obs(2, 2, 0.0f, 1.0f));  // past obs_dim
  siglab_env_spec view = spec.view();
  const auto now = siglab::sdk::EnvSpec::from_view(view);
  CHECK(now.obs_low == spec.obs_low);
  CHECK(now.obs_high == spec.obs_high);
  // A 1.1 struct ends after demo_episodes: the pointers are not read even if the memory holds them.
  view.struct_size = static_cast<uint32_t>(offsetof(siglab_env_spec, demo_episodes) + sizeof(uint32_t));
  const auto old = siglab::sdk::EnvSpec::from_view(view);
  CHECK_FALSE(old.has_obs_bounds());
  CHECK(old.obs_dim == 3);
  // A spec without bounds gives NULL pointers.
  siglab::sdk::EnvSpec none;
  none.obs_dim = 2;
  CHECK(none.view().obs_low == nullptr);
  CHECK(none.view().obs_high == nullptr);
}
