// OEFD: the Q-filter, the filtered behaviour-cloning loss by hand and by central differences
// through the actor, its weight and decay, what it asks of the host, its config.
#include "algo_test_util.hpp"
#include "grad_check.hpp"
#include "nn_test_util.hpp"

#include "oefd.hpp"

#include <catch2/catch.hpp>

using namespace siglab;
using algorithms::Oefd;
using algorithms::OefdConfig;

namespace {

OefdConfig small_config() {
  OefdConfig c = OefdConfig::defaults();
  c.td3.hidden = {32, 32};
  c.td3.batch_size = 16;
  c.demo_batch_size = 12;
  return c;
}

nn::Tensor row(std::initializer_list<float> v) {
  nn::Tensor t(1, static_cast<int>(v.size()));
  int j = 0;
  for (float x : v) t.map()(0, j++) = x;
  return t;
}

}  // namespace

TEST_CASE("the Q-filter keeps exactly the samples whose demo action has the higher Q", "[oefd][qfilter]") {
  const nn::Tensor q_demo = row({1.0f, -2.0f, 3.0f, 0.5f, -1.0f}), q_policy = row({0.0f, -1.0f, 3.0f, 0.4f, -3.0f});
  nn::Tensor f(1, 5);
  algorithms::q_filter(q_demo.cmap(), q_policy.cmap(), f.map());
  const std::vector<float> expected{1, 0, 0, 1, 1};  // a tie (3 vs 3) does not pass
  for (int j = 0; j < 5; ++j) CHECK(f.map()(0, j) == expected[j]);
}

TEST_CASE("the filtered BC loss: sum(l f) / sum(f), 0 when nothing passes", "[oefd][qfilter]") {
  nn::Tensor pi(2, 3), demo(2, 3), d(2, 3);
  pi.map() << 0.5f, 0.0f, 1.0f, -0.5f, 0.2f, 0.0f;
  demo.map() << 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f;
  const nn::Tensor f = row({1.0f, 0.0f, 1.0f});
  // l = (0.5, 0.04, 1.0); kept: samples 0 and 2 -> (0.5 + 1.0) / 2
  const auto bc = algorithms::filtered_bc_loss(pi.cmap(), demo.cmap(), f.cmap(), 2.0f, d.map());
  CHECK(bc.kept == 2);
  CHECK(bc.loss == Approx(0.75));
  CHECK(d.map()(0, 0) == Approx(2.0f * 2.0f * 0.5f / 2.0f));  // weight * 2 (pi - a) / kept
  CHECK(d.map()(0, 1) == 0.0f);
  CHECK(d.map()(1, 1) == 0.0f);  // filtered out: no gradient
  const nn::Tensor none = row({0.0f, 0.0f, 0.0f});
  const auto zero = algorithms::filtered_bc_loss(pi.cmap(), demo.cmap(), none.cmap(), 1.0f, d.map());
  CHECK(zero.loss == 0.0);
  CHECK(zero.kept == 0);
  CHECK(d.map().isZero());
}

TEST_CASE("OEFD actor gradient (-Q1 + lambda L_BC) matches central differences", "[oefd][grad]") {
  OefdConfig c = small_config();
  c.bc_weight = 3.0f;
  Oefd oefd(c, 3, 2, 5);
  test::FakeBatch b(16, 3, 2, 6), demos(12, 3, 2, 7);
  auto loss = [&] {
    double l = oefd.actor_loss(b.view);  // writes the gradients first; the penalty adds to them
    l += oefd.actor_penalty(&demos.view);
    return l;
  };
  loss();
  nn::Mlp& actor = oefd.actor();
  const std::vector<float> g(actor.grads().begin(), actor.grads().end());
  CHECK(oefd.last_bc().kept > 0);
  const auto r = test::check_gradient(actor.params(), g, test::mlp_param_indices(actor), loss, {1e-3});
  INFO("checked " << r.checked << " skipped " << r.skipped << " " << r.first_failure);
  CHECK(r.ok(0.2));  // the filter switches where Q1(s, pi) crosses Q1(s, a_E): those entries skip
}

TEST_CASE("OEFD asks for demos and a demo batch, the BC weight decays per update", "[oefd]") {
  OefdConfig c = small_config();
  c.bc_decay = 0.5f;
  Oefd oefd(c, 3, 2, 1);
  CHECK(oefd.info().wants_demos);
  CHECK(oefd.info().demo_batch_size == 12);
  CHECK(oefd.bc_weight() == 1.0f);
  test::FakeBatch b(16, 3, 2, 2), demos(12, 3, 2, 3);
  oefd.update(b.view, &demos.view, 0);
  oefd.update(b.view, &demos.view, 1);
  CHECK(oefd.bc_weight() == Approx(0.25f));
  // Without a demo batch the actor loss is TD3's alone.
  CHECK(oefd.actor_penalty(nullptr) == 0.0);
}

TEST_CASE("OEFD config: the schema's defaults, and demos cannot be turned off", "[oefd][config]") {
  const auto schema = nlohmann::json::parse(Oefd::config_schema);
  nlohmann::json defaults = nlohmann::json::object();
  for (const auto& [key, prop] : schema.at("properties").items())
    if (prop.contains("default")) defaults[key] = prop.at("default");
  // The schema is the one source of these values (tests/unit/sdk/schema_defaults_test.cpp checks every key).
  const OefdConfig c = OefdConfig::from_json(defaults);
  CHECK(c.demo_batch_size == 128);
  CHECK(c.bc_weight == 1.0f);
  CHECK(c.td3.use_demos);
  for (const char* bad : {R"({"use_demos": false})", R"({"demo_batch_size": 0})", R"({"bc_weight": -1})", R"({"bc": 1})"}) {
    INFO(bad);
    CHECK_THROWS_AS(OefdConfig::from_json(nlohmann::json::parse(bad)), sdk::Error);
  }
}
