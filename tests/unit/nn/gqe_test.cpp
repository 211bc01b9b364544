// GQE: SAC with a lambda-return target over windows. n = 1 is SAC; the critic gradient on window
// batches (strided first steps); updates on windows from a real buffer; determinism; config.
#include "algo_test_util.hpp"
#include "grad_check.hpp"
#include "nn_test_util.hpp"
#include "window_batch.hpp"

#include "gqe.hpp"

#include <catch2/catch.hpp>

using namespace siglab;
using algorithms::Gqe;
using algorithms::GqeConfig;
using algorithms::Sac;

namespace {

GqeConfig small_config(uint32_t n, bool mcac = false) {
  GqeConfig c = GqeConfig::defaults();
  c.sac.hidden = {32, 32};
  c.sac.batch_size = 16;
  c.sac.mcac = mcac;
  c.n = n;
  c.lambda = 0.9f;
  return c;
}

}  // namespace

TEST_CASE("GQE with windows of one step is SAC: the same target from the same seed", "[gqe]") {
  for (const bool mcac : {false, true}) {
    const GqeConfig c = small_config(1, mcac);
    Gqe gqe(c, 3, 2, 7);
    Sac sac(c.sac, 3, 2, 7);
    test::FakeBatch b(16, 3, 2, 8);
    gqe.compute_target(b.view);
    sac.compute_target(b.view);
    for (int i = 0; i < 16; ++i) CHECK(gqe.target()(0, i) == Approx(sac.target()(0, i)).epsilon(1e-5));
  }
}

TEST_CASE("GQE asks the host for windows of n steps and trains on their first steps", "[gqe]") {
  const GqeConfig c = small_config(4);
  Gqe gqe(c, 3, 2, 1);
  CHECK(gqe.info().seq_len == 4);
  test::WindowBatch w(16, 4, 3, 2, 2);
  gqe.compute_target(w.view);
  for (int i = 0; i < 16; ++i) CHECK(std::isfinite(gqe.target()(0, i)));
  // The critic loss gradient by central differences, on a window batch (strided first steps).
  for (int i = 0; i < 2; ++i) {
    gqe.critic_loss(w.view);
    nn::Mlp& net = gqe.critic(i).net();
    const std::vector<float> g(net.grads().begin(), net.grads().end());
    const auto r = test::check_gradient(net.params(), g, test::mlp_param_indices(net),
                                        [&] { return gqe.critic_loss(w.view).loss; }, {1e-3});
    INFO("critic " << i << ": checked " << r.checked << " skipped " << r.skipped << " " << r.first_failure);
    CHECK(r.ok());
  }
  // A batch of single transitions is refused: the target needs windows.
  test::FakeBatch single(16, 3, 2, 3);
  CHECK_THROWS_AS(gqe.update(single.view, nullptr, 0), sdk::Error);
}

TEST_CASE("GQE updates on windows are deterministic given the seed and resume bit-exactly", "[gqe][determinism]") {
  const GqeConfig c = small_config(8, true);
  Gqe a(c, 3, 2, 11), b(c, 3, 2, 11), other(c, 3, 2, 12);
  test::WindowBatch w(16, 8, 3, 2, 13);
  for (int k = 0; k < 3; ++k) {
    a.update(w.view, nullptr, k);
    b.update(w.view, nullptr, k);
    other.update(w.view, nullptr, k);
  }
  CHECK(a.save_state() == b.save_state());
  CHECK(a.save_state() != other.save_state());
  Gqe resumed(c, 3, 2, 99);
  resumed.load_state(a.save_state());
  a.update(w.view, nullptr, 3);
  resumed.update(w.view, nullptr, 3);
  CHECK(a.save_state() == resumed.save_state());
}

TEST_CASE("GQE config: the schema's defaults, n and lambda are checked, SAC refuses them", "[gqe][config]") {
  const auto schema = nlohmann::json::parse(Gqe::config_schema);
  nlohmann::json defaults = nlohmann::json::object();
  for (const auto& [key, prop] : schema.at("properties").items())
    if (prop.contains("default")) defaults[key] = prop.at("default");
  // The schema is the one source of these values (tests/unit/sdk/schema_defaults_test.cpp checks every key).
  const GqeConfig c = GqeConfig::from_json(defaults);
  CHECK(c.n == 16);
  CHECK(c.lambda == 0.9f);
  CHECK(c.sac.hidden == std::vector<int>{256, 256});
  CHECK(c.sac.alpha == 0.2f);
  CHECK(GqeConfig::from_json({{"n", 32}, {"lambda", 0.95}, {"mcac", true}}).n == 32);
  for (const char* bad : {R"({"n": 0})", R"({"lambda": 1.5})", R"({"n": "long"})", R"({"lamda": 0.9})"}) {
    INFO(bad);
    CHECK_THROWS_AS(GqeConfig::from_json(nlohmann::json::parse(bad)), sdk::Error);
  }
  CHECK_THROWS_AS(algorithms::SacConfig::from_json({{"n", 4}}), sdk::Error);
}
