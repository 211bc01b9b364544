// CQL: the conservative term against a direct computation on a tiny network and by central
// differences; weight 0 is SAC; the term pushes Q down off the data; defaults and config.
#include "algo_test_util.hpp"
#include "grad_check.hpp"
#include "nn_test_util.hpp"

#include "cql.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace siglab;
using algorithms::Cql;
using algorithms::CqlConfig;

namespace {

struct TinyPenalty {
  static constexpr int n = 3, N = 2, k = 3 * N, cols = (k + 1) * n;
  nn::QFunction q{2, 1, {4}};
  nn::Tensor obs{2, cols}, act{1, cols}, offset{1, k * n};
  algorithms::PenaltyScratch scratch;
  int chunk_states = 2;  // chunks of 2, 1 states: a partial last chunk

  TinyPenalty() {
    sdk::Rng rng(3);
    q.net().init(nn::Init::xavier_uniform, rng);
    test::fill_normal(obs.map(), rng);
    test::fill_normal(act.map(), rng, 0.5);
    test::fill_normal(offset.map(), rng);
  }
  algorithms::PenaltyInput input() const { return {obs.cmap(), act.cmap(), offset.cmap(), n, N, chunk_states}; }
  double value(float weight, float temperature) {
    for (float& g : q.net().grads()) g = 0.0f;
    return algorithms::conservative_penalty(q, scratch, input(), weight, temperature);
  }
  // The same term, one column at a time, in long double.
  long double direct(float weight, float temperature) {
    nn::QWorkspace one;
    auto column = [](const nn::Tensor& t, int c) { return nn::map_of(t.data() + c * t.ld(), t.rows(), 1, t.ld()); };
    auto q_at = [&](int c) { return static_cast<long double>(q.forward(one, column(obs, c), column(act, c))(0, 0)); };
    long double lse = 0, data = 0;
    for (int i = 0; i < n; ++i) {
      long double sum = 0;
      for (int j = 0; j < k; ++j) sum += std::exp((q_at(j * n + i) + offset.map()(0, j * n + i)) / temperature);
      lse += temperature * std::log(sum);
      data += q_at(k * n + i);
    }
    return weight * (lse - data) / n;
  }
};

CqlConfig small_config(float weight) {
  CqlConfig c = CqlConfig::defaults();
  c.sac.hidden = {16, 16};
  c.sac.batch_size = 8;
  c.samples = 3;
  c.weight = weight;
  return c;
}

}  // namespace

TEST_CASE("the CQL term equals a direct logsumexp computation on a tiny network, in chunks of any size", "[cql]") {
  TinyPenalty p;
  for (const int chunk : {1, 2, 3}) {
    p.chunk_states = chunk;
    for (const float temperature : {1.0f, 0.5f}) {
      INFO("temperature " << temperature << ", chunks of " << chunk << " states");
      CHECK(p.value(2.0f, temperature) == Approx(static_cast<double>(p.direct(2.0f, temperature))).epsilon(1e-5));
    }
  }
}

TEST_CASE("the CQL term's critic gradient matches central differences", "[cql][grad]") {
  TinyPenalty p;
  p.value(1.5f, 1.0f);
  const std::vector<float> g(p.q.net().grads().begin(), p.q.net().grads().end());
  const auto r = test::check_gradient(p.q.net().params(), g, test::mlp_param_indices(p.q.net()),
                                      [&] { return p.value(1.5f, 1.0f); }, {1e-3});
  INFO("checked " << r.checked << " skipped " << r.skipped << " " << r.first_failure);
  CHECK(r.ok());
}

TEST_CASE("CQL with weight 0 is SAC with CQL's settings, update for update", "[cql]") {
  const CqlConfig c = small_config(0.0f);
  Cql cql(c, 3, 2, 4);
  algorithms::Sac sac(c.sac, 3, 2, 4);
  test::FakeBatch b(8, 3, 2, 5);
  for (int k = 0; k < 3; ++k) {
    cql.update(b.view, nullptr, k);
    sac.update(b.view, nullptr, k);
  }
  CHECK(cql.save_state() == sac.save_state());
}

TEST_CASE("the CQL term lowers Q off the data relative to the data actions", "[cql]") {
  // The same batch, 200 updates with and without the term (a large critic step, so the effect
  // shows within them): the gap Q(s, a_data) - Q(s, a_unif) must grow when the term is on.
  test::FakeBatch b(8, 3, 2, 6);
  auto gap_after = [&](float weight) {
    CqlConfig c = small_config(weight);
    c.sac.critic_lr = 1e-2f;
    Cql cql(c, 3, 2, 7);
    for (int k = 0; k < 200; ++k) cql.update(b.view, nullptr, k);
    sdk::Rng rng(8);
    nn::Tensor unif(2, 8);
    for (int j = 0; j < 8; ++j)
      for (int d = 0; d < 2; ++d) unif.map()(d, j) = static_cast<float>(rng.uniform(-1.0, 1.0));
    nn::QWorkspace ws;
    const nn::ConstMatMap obs = nn::batch_view(b.obs.data(), 3, 8);
    const double q_data = cql.critic(0).forward(ws, obs, nn::batch_view(b.act.data(), 2, 8)).cast<double>().mean();
    const double q_unif = cql.critic(0).forward(ws, obs, unif.cmap()).cast<double>().mean();
    return q_data - q_unif;
  };
  const double without = gap_after(0.0f), with = gap_after(5.0f);
  INFO("gap without " << without << ", with " << with);
  CHECK(with > without + 0.5);
}

TEST_CASE("CQL defaults: demos, 10,000 pretraining updates, batch 1024, 32/32, auto alpha from 1", "[cql][config]") {
  Cql cql(CqlConfig::defaults(), 3, 2, 1);
  CHECK(cql.info().wants_demos);
  CHECK(cql.info().pretrain_updates == 10000);
  CHECK(cql.info().batch_size == 1024);
  CHECK(cql.alpha() == 1.0f);
  const auto schema = nlohmann::json::parse(Cql::config_schema);
  nlohmann::json defaults = nlohmann::json::object();
  for (const auto& [key, prop] : schema.at("properties").items())
    if (prop.contains("default")) defaults[key] = prop.at("default");
  // The schema is the one source of these values (tests/unit/sdk/schema_defaults_test.cpp checks every key).
  const CqlConfig c = CqlConfig::from_json(defaults);
  CHECK(c.sac.hidden == std::vector<int>{32, 32});
  CHECK(c.sac.batch_size == 1024);
  CHECK(c.sac.critic_grad_clip == 1.0f);
  CHECK(c.sac.pretrain_updates == 10000);
  CHECK(c.sac.auto_alpha);
  CHECK(c.sac.alpha == 1.0f);
  CHECK(c.sac.use_demos);
  CHECK(c.samples == 10);
  CHECK(CqlConfig::from_json({{"hidden", {256, 256}}, {"batch_size", 256}}).sac.hidden == std::vector<int>{256, 256});
  for (const char* bad : {R"({"auto_alpha": false})", R"({"cql_samples": 0})", R"({"cql_temperature": 0})", R"({"cql": 1})"}) {
    INFO(bad);
    CHECK_THROWS_AS(CqlConfig::from_json(nlohmann::json::parse(bad)), sdk::Error);
  }
}
