// SAC: critic and actor loss gradients by central differences, the actor step forming no critic
// weight gradients, MCAC through the shared target, divergence, determinism, save/load, the ABI.
#include "algo_test_util.hpp"
#include "critic_grad_check.hpp"
#include "grad_check.hpp"
#include "nn_test_util.hpp"

#include "sac.hpp"

#include <siglab/sdk/plugin.hpp>

#include <catch2/catch.hpp>

#include <cstring>

using namespace siglab;
using algorithms::Sac;
using algorithms::SacConfig;

namespace {

SacConfig small_config() { return test::small_config<SacConfig>(); }

}  // namespace

TEST_CASE("SAC critic loss gradient matches central differences (both critics)", "[sac][grad]") {
  Sac sac(small_config(), 3, 2, 1);
  const test::FakeBatch b(16, 3, 2, 2);
  test::check_critic_gradients(sac, b.view);
}

TEST_CASE("SAC actor loss gradient matches central differences, critics get no weight gradients", "[sac][grad]") {
  SacConfig c = small_config();
  c.alpha = 0.3f;
  Sac sac(c, 3, 2, 3);
  test::FakeBatch b(16, 3, 2, 4);
  nn::Tensor eps(2, 16);
  sdk::Rng rng(5);
  test::fill_normal(eps.map(), rng);
  const nn::ConstMatMap e = eps.cmap();
  for (int i = 0; i < 2; ++i)
    for (float& g : sac.critic(i).net().grads()) g = 7.0f;
  sac.actor_loss(b.view, &e);
  for (int i = 0; i < 2; ++i)
    for (float g : sac.critic(i).net().grads()) REQUIRE(g == 7.0f);
  nn::Mlp& actor = sac.actor();
  const std::vector<float> g(actor.grads().begin(), actor.grads().end());
  const auto r = test::check_gradient(actor.params(), g, test::mlp_param_indices(actor),
                                      [&] { return sac.actor_loss(b.view, &e).loss; }, {1e-3});
  INFO("checked " << r.checked << " skipped " << r.skipped << " " << r.first_failure);
  CHECK(r.ok());
}

TEST_CASE("SAC target: MCAC is max(TD target, G) where G is finite, terminals drop the bootstrap", "[sac][mcac]") {
  SacConfig plain = small_config(), mcac = small_config();
  mcac.mcac = true;
  Sac a(plain, 3, 2, 9), m(mcac, 3, 2, 9);  // same seed: same networks and noise
  test::FakeBatch b(16, 3, 2, 10);
  a.compute_target(b.view);
  m.compute_target(b.view);
  const auto ya = a.target(), ym = m.target();
  int raised = 0;
  for (int i = 0; i < 16; ++i) {
    const float g = b.mc_return[i];
    const float expect = std::isfinite(g) ? std::max(ya(0, i), g) : ya(0, i);
    REQUIRE(ym(0, i) == expect);
    raised += ym(0, i) != ya(0, i);
  }
  CHECK(raised > 0);
  // A terminal keeps only the reward: r + 0 * (...) with the same networks.
  for (int i = 0; i < 16; ++i)
    if (b.mask[i] == 0.0f) CHECK(ya(0, i) == b.reward[i]);
  CHECK(m.info().mc_returns);
  CHECK(m.info().wants_demos);
  CHECK_FALSE(a.info().mc_returns);
  CHECK(a.info().batch_size == 16);
}

TEST_CASE("SAC update reports losses and a NaN batch raises SIGLAB_E_NUMERIC", "[sac]") {
  struct Sink {
    std::vector<std::string> keys;
    static void report(void* ctx, const char* key, double) { static_cast<Sink*>(ctx)->keys.push_back(key); }
  } sink;
  siglab_host host{};
  host.struct_size = sizeof(host);
  host.context = &sink;
  host.report_scalar = &Sink::report;
  SacConfig c = small_config();
  c.auto_alpha = true;
  Sac sac(c, 3, 2, 11, &host);
  test::FakeBatch b(16, 3, 2, 12);
  const float alpha0 = sac.alpha();
  for (int k = 0; k < 3; ++k) sac.update(b.view, nullptr, k);
  CHECK(sac.alpha() != alpha0);
  for (const char* key : {"loss/critic", "loss/actor", "alpha", "q/mean", "loss/alpha"})
    CHECK(std::find(sink.keys.begin(), sink.keys.end(), key) != sink.keys.end());
  b.reward[3] = std::numeric_limits<float>::quiet_NaN();
  try {
    sac.update(b.view, nullptr, 4);
    FAIL("no exception");
  } catch (const sdk::Error& e) {
    CHECK(e.status() == SIGLAB_E_NUMERIC);
  }
}

TEST_CASE("SAC is deterministic given the seed, and save/load resumes bit-exactly", "[sac][determinism]") {
  const SacConfig c = small_config();
  Sac a(c, 3, 2, 21), b(c, 3, 2, 21), other(c, 3, 2, 22);
  test::FakeBatch batch(16, 3, 2, 23);
  for (int k = 0; k < 4; ++k) {
    a.update(batch.view, nullptr, k);
    b.update(batch.view, nullptr, k);
    other.update(batch.view, nullptr, k);
  }
  CHECK(a.save_state() == b.save_state());
  CHECK(a.save_state() != other.save_state());

  const std::vector<uint8_t> state = a.save_state();
  Sac resumed(c, 3, 2, 999);
  resumed.load_state(state);
  CHECK(resumed.save_state() == state);
  float act_a[2 * 4], act_r[2 * 4];
  for (int k = 0; k < 3; ++k) {
    a.update(batch.view, nullptr, 10 + k);
    resumed.update(batch.view, nullptr, 10 + k);
  }
  a.act(batch.obs.data(), 4, false, act_a);
  resumed.act(batch.obs.data(), 4, false, act_r);
  CHECK(std::memcmp(act_a, act_r, sizeof act_a) == 0);
  CHECK(a.save_state() == resumed.save_state());
  for (float v : act_a) CHECK(std::abs(v) <= 1.0f);

  std::vector<uint8_t> broken = state;
  broken.pop_back();
  CHECK_THROWS_AS(resumed.load_state(broken), sdk::Error);
  Sac wide(SacConfig::defaults(), 3, 2, 1);
  CHECK_THROWS_AS(wide.load_state(state), sdk::Error);
}

TEST_CASE("SAC through the C ABI: config defaults, bad configs, info", "[sac][abi]") {
  const siglab_algorithm_api* api = sdk::detail::algorithm_table<Sac>();
  siglab_env_spec spec{};
  spec.struct_size = sizeof(spec);
  spec.obs_dim = 3;
  spec.act_dim = 1;
  char error[256] = {};
  siglab_create_args args{};
  args.struct_size = sizeof(args);
  args.abi_version = SIGLAB_ABI_VERSION;
  args.env_spec = &spec;
  args.seed = 1;
  args.error = error;
  args.error_capacity = sizeof error;

  args.config_json = R"({"mcac": true, "hidden": [64, 64], "pretrain_updates": 2000})";
  siglab_instance* inst = nullptr;
  REQUIRE(api->create(&args, &inst) == SIGLAB_OK);
  siglab_algorithm_info info{};
  info.struct_size = sizeof(info);
  REQUIRE(api->get_info(inst, &info) == SIGLAB_OK);
  CHECK(info.batch_size == 256);
  CHECK(info.mc_returns == 1);
  CHECK(info.wants_demos == 1);
  CHECK(info.pretrain_updates == 2000);
  float obs[3] = {0.1f, 0.2f, 0.3f}, act[1];
  CHECK(api->act(inst, obs, 1, 3, 1, act, 1) == SIGLAB_OK);
  CHECK(std::abs(act[0]) <= 1.0f);
  api->destroy(inst);

  for (const char* bad : {R"({"gamma": 1.5})", R"({"lerning_rate": 0.1})", R"({"hidden": []})",
                          R"({"actor_init": "he"})", R"({"batch_size": "big"})"}) {
    args.config_json = bad;
    INFO(bad);
    CHECK(api->create(&args, &inst) == SIGLAB_E_BAD_CONFIG);
  }
  // The schema parses and declares every key from_json accepts, with the same defaults.
  const auto schema = nlohmann::json::parse(Sac::config_schema);
  nlohmann::json defaults = nlohmann::json::object();
  for (const auto& [key, prop] : schema.at("properties").items())
    if (prop.contains("default")) defaults[key] = prop.at("default");
  // The schema is the one source of these values (tests/unit/sdk/schema_defaults_test.cpp checks every key).
  const SacConfig c = SacConfig::from_json(defaults);
  CHECK(c.hidden == std::vector<int>{256, 256});
  CHECK(c.gamma == 0.99f);
  CHECK(c.tau == 0.005f);
  CHECK(c.alpha == 0.2f);
  CHECK(c.batch_size == 256);
  CHECK(c.actor_init == nn::Init::xavier_uniform);
  CHECK(c.critic_init == nn::Init::pytorch_default);
  CHECK_FALSE(c.mcac);
  CHECK_FALSE(c.target_entropy.has_value());
}
