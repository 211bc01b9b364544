// The Sig generator as the host drives it: l0 event, reported scalars, advice, B trajectories every
// B timesteps of length H_sig, config refusals, and a save/load round trip.
#include <catch2/catch.hpp>

#include "sig.hpp"
#include "sig_fakes.hpp"

#include <siglab/sdk/plugin.hpp>

using namespace siglab;

namespace {

sdk::EnvSpec task_spec() {
  sdk::EnvSpec s;
  s.obs_dim = 2;
  s.act_dim = 1;
  s.horizon = 10;
  s.act_low = {-1.0f};
  s.act_high = {1.0f};
  s.reward_levels = {-1.0f, 0.0f};
  s.level_terminal = {0, 1};
  s.level_success = {0, 1};
  return s;
}

// s' = s + 0.1 (a, -a), reward -1 everywhere.
test::FakeReplay linear_data() {
  test::FakeReplay r(2, 1);
  sdk::Rng rng(2);
  for (int i = 0; i < 64; ++i) {
    const float x = float(rng.uniform(-1, 1)), y = float(rng.uniform(-1, 1)), a = float(rng.uniform(-1, 1));
    r.add({x, y}, {a}, -1.0f, {x + 0.1f * a, y - 0.1f * a});
  }
  return r;
}

sig::SigConfig small_config() {
  sig::SigConfig c = sig::SigConfig::from_json(nlohmann::json::object());
  c.hidden = {16};
  c.batch_size = 32;
  c.sim_lr = c.avm_lr = c.rim_lr = 1e-2f;
  c.imagine_batch = 3;
  return c;
}

}  // namespace

TEST_CASE("the schema's defaults are the paper's values and from_json refuses bad keys", "[sig][config]") {
  const auto c = sig::SigConfig::from_json(nlohmann::json::object());
  CHECK(c.hidden == std::vector<int>{256, 256});
  CHECK(c.batch_size == 256);
  CHECK(c.eps0 == 0.01f);
  CHECK(c.k_consecutive == 1000);
  CHECK(c.uncertain == sig::UncertainPolicy::discard);
  CHECK(c.use_avm);
  CHECK(c.imagine_batch == 1);
  const auto schema = nlohmann::json::parse(sig::kSigConfigSchema);
  CHECK(schema["properties"]["eps0"]["default"] == 0.01);
  CHECK(schema["properties"]["k_consecutive"]["default"] == 1000);
  CHECK(schema["properties"].size() == 24);
  CHECK(c.schedule_loss == sig::ScheduleLoss::l_ssg);
  CHECK_THROWS_WITH(sig::SigConfig::from_json({{"schedule_loss", "l_s"}}), Catch::Contains("schedule_loss"));
  CHECK(c.train_every == 1);
  CHECK(sig::SigConfig::from_json({{"train_every", 4}}).train_every == 4);
  CHECK_THROWS_WITH(sig::SigConfig::from_json({{"train_every", 0}}), Catch::Contains("train_every"));
  // RIM: the levels classifier by default (docs/results.md measured why), the paper's l1 on request.
  CHECK(c.rim == sig::RimKind::levels);
  CHECK(c.rim_confidence == 0.9f);
  CHECK(c.holdout == 0.1f);
  CHECK(c.obs_bounds == sig::BoundsPolicy::clip);
  CHECK(sig::SigConfig::from_json({{"rim", "l1"}}).rim == sig::RimKind::l1);
  CHECK_THROWS_WITH(sig::SigConfig::from_json({{"rim", "l2"}}), Catch::Contains("rim"));
  CHECK_THROWS_WITH(sig::SigConfig::from_json({{"r_maxx", 0.1}}), Catch::Contains("unknown key"));
  CHECK_THROWS_WITH(sig::SigConfig::from_json({{"uncertain", "skip"}}), Catch::Contains("uncertain"));
  CHECK_THROWS_WITH(sig::SigConfig::from_json({{"r_max", 2}}), Catch::Contains("r_max"));
}

TEST_CASE("train, advise and imagine as the trainer calls them", "[sig][generator]") {
  test::RecordingHost host;
  sig::Sig gen(small_config(), task_spec(), 5, &host.host);
  test::FakeReplay data = linear_data();
  const siglab_sampler sampler = data.c_api();

  const sdk::Advice before = gen.advise(0);
  CHECK(before.horizon == 0);
  CHECK(before.sample_ratio == 0.0f);
  CHECK(std::isnan(before.model_loss));

  for (int t = 1; t <= 60; ++t) gen.train(sdk::Sampler(&sampler), t);
  REQUIRE(host.events.size() == 1);
  CHECK(host.events[0].first == "l0");
  const auto l0 = nlohmann::json::parse(host.events[0].second);
  CHECK(l0["l0"].get<double>() == Approx(host.scalars["sig/l_ssg"].front()));
  CHECK(host.scalars["sig/l_ssg"].size() == 60);
  CHECK(host.scalars["sig/l_ssg"].back() < host.scalars["sig/l_ssg"].front());
  for (const char* k : {"sig/l_s", "sig/l_a", "sig/l_r", "sig/l_sa"}) CHECK(host.scalars[k].size() == 60);

  const sdk::Advice a = gen.advise(60);
  CHECK(a.model_loss == gen.sii().last_loss());
  CHECK(a.horizon == sig::Sii::horizon_for(a.model_loss, *gen.sii().l0(), 10));
  CHECK(a.sample_ratio == Approx(sig::Sii::ratio_for(a.model_loss, *gen.sii().l0(), 0.125f)));
  REQUIRE(a.horizon > 0);
  CHECK(a.loss_mean == Approx(gen.sii().mean()));
  for (const char* k : {"sig/mu", "sig/sigma", "sig/h_sig", "sig/r_sig"}) CHECK(host.scalars[k].size() == 1);

  // RIM forced to level 0 (-1) everywhere, p ~ 1: every imagined step is certain and non-terminal.
  for (float& p : gen.ssg().rim().params()) p = 0.0f;
  gen.ssg().rim().layers().back().bias(gen.ssg().rim().params().data())(0) = 10.0f;
  test::ConstantPolicy policy{{0.5f}};
  test::RecordingSink sink;
  const siglab_policy p = policy.c_api();
  const siglab_transition_sink s = sink.c_api();
  for (int t = 0; t < 2; ++t) gen.imagine(sdk::Sampler(&sampler), sdk::Policy(&p), sdk::TransitionSink(&s), 61 + t);
  CHECK(sink.trajectories.empty());  // B = 3: nothing until the third timestep
  gen.imagine(sdk::Sampler(&sampler), sdk::Policy(&p), sdk::TransitionSink(&s), 63);
  REQUIRE(sink.trajectories.size() == 3);
  for (const auto& t : sink.trajectories) CHECK(t.reward.size() == a.horizon);
  CHECK(gen.totals().transitions == 3 * int64_t(a.horizon));
  CHECK(host.scalars["sig/imagined_transitions"] == std::vector<double>{0, 0, 3.0 * a.horizon});
  CHECK(host.scalars["sig/rejected_uncertain"] == std::vector<double>{0, 0, 0});
}

TEST_CASE("train_every k: one SSG update every k timesteps, the first call always", "[sig][generator]") {
  test::RecordingHost host;
  sig::SigConfig c = small_config();
  c.train_every = 4;
  sig::Sig gen(c, task_spec(), 5, &host.host);
  test::FakeReplay data = linear_data();
  const siglab_sampler sampler = data.c_api();
  for (int t = 1; t <= 20; ++t) gen.train(sdk::Sampler(&sampler), t);
  // Timestep 1 (the first call), then 4, 8, 12, 16, 20.
  CHECK(host.scalars["sig/l_ssg"].size() == 6);
  CHECK(host.events.size() == 1);
  CHECK(gen.sii().l0().has_value());
}

TEST_CASE("schedule_loss without_l_a: SII reads L_S + L_R while AVM still trains", "[sig][generator]") {
  test::FakeReplay data = linear_data();
  const siglab_sampler sampler = data.c_api();
  auto run = [&](sig::ScheduleLoss which) {
    test::RecordingHost host;
    sig::SigConfig c = small_config();
    c.schedule_loss = which;
    sig::Sig gen(c, task_spec(), 5, &host.host);
    for (int t = 1; t <= 30; ++t) gen.train(sdk::Sampler(&sampler), t);
    const auto& sc = host.scalars;
    REQUIRE(sc.at("sig/l_a").size() == 30);
    const double first_without = sc.at("sig/l_s").front() + sc.at("sig/l_r").front();
    const double last_without = sc.at("sig/l_s").back() + sc.at("sig/l_r").back();
    const auto l0 = nlohmann::json::parse(host.events.at(0).second);
    CHECK(l0["schedule_loss"] == (which == sig::ScheduleLoss::l_ssg ? "l_ssg" : "without_l_a"));
    if (which == sig::ScheduleLoss::l_ssg) {
      CHECK(*gen.sii().l0() == Approx(sc.at("sig/l_ssg").front()));
      CHECK(gen.sii().last_loss() == Approx(sc.at("sig/l_ssg").back()));
    } else {
      CHECK(*gen.sii().l0() == Approx(first_without));
      CHECK(gen.sii().last_loss() == Approx(last_without));
      CHECK(l0["l0"].get<double>() == Approx(first_without));
    }
    CHECK(sc.at("sig/l_a").back() > 0.0);  // AVM trains either way
    return sc.at("sig/l_ssg");
  };
  // The option changes only what the schedules read: SSG's training, and so every loss, is the same.
  CHECK(run(sig::ScheduleLoss::l_ssg) == run(sig::ScheduleLoss::without_l_a));
}

TEST_CASE("save_state/load_state restore the generator, a foreign state is refused", "[sig][generator]") {
  sig::Sig a(small_config(), task_spec(), 5);
  test::FakeReplay data = linear_data();
  const siglab_sampler sampler = data.c_api();
  for (int t = 1; t <= 20; ++t) a.train(sdk::Sampler(&sampler), t);
  const auto bytes = a.save_state();

  sig::Sig b(small_config(), task_spec(), 77);
  b.load_state(bytes);
  CHECK(b.save_state() == bytes);
  const sdk::Advice x = a.advise(21), y = b.advise(21);
  CHECK(x.model_loss == y.model_loss);
  CHECK(x.loss_std == y.loss_std);
  CHECK(x.horizon == y.horizon);
  // The same next update on both.
  test::FakeReplay d2 = linear_data();
  const siglab_sampler s2 = d2.c_api();
  test::FakeReplay d3 = linear_data();
  const siglab_sampler s3 = d3.c_api();
  a.train(sdk::Sampler(&s2), 21);
  b.train(sdk::Sampler(&s3), 21);
  CHECK(a.last_losses().l_ssg() == b.last_losses().l_ssg());

  auto truncated = bytes;
  truncated.resize(bytes.size() / 2);
  CHECK_THROWS_WITH(b.load_state(truncated), Catch::Contains("sig load_state"));
  sdk::EnvSpec other = task_spec();
  other.obs_dim = 3;
  sig::Sig c(small_config(), other, 5);
  CHECK_THROWS_WITH(c.load_state(bytes), Catch::Contains("other dimensions"));
}

TEST_CASE("the plugin's C table creates a generator from a validated config", "[sig][abi]") {
  const siglab_generator_api* api = sdk::detail::generator_table<sig::Sig>();
  const sdk::EnvSpec spec = task_spec();
  const siglab_env_spec view = spec.view();
  char err[256] = {};
  siglab_create_args args{};
  args.struct_size = sizeof args;
  args.abi_version = SIGLAB_ABI_VERSION;
  args.config_json = R"({"hidden": [8], "r_max": 0.25})";
  args.env_spec = &view;
  args.error = err;
  args.error_capacity = sizeof err;
  siglab_instance* inst = nullptr;
  REQUIRE(api->create(&args, &inst) == SIGLAB_OK);
  siglab_advice adv{};
  adv.struct_size = sizeof adv;
  CHECK(api->advise(inst, 0, &adv) == SIGLAB_OK);
  CHECK(adv.horizon == 0);
  api->destroy(inst);
  args.config_json = R"({"eps0": -1})";
  CHECK(api->create(&args, &inst) == SIGLAB_E_BAD_CONFIG);
  CHECK_THAT(std::string(err), Catch::Contains("eps0"));
}

namespace {
// A FakeReplay sampler that also offers sample_distinct (ABI 1.2), counting its calls.
struct DistinctCounting {
  test::FakeReplay* data;
  int distinct_calls = 0;
  uint32_t last_n = 0;
  siglab_sampler c_api() {
    siglab_sampler s = data->c_api();
    s.context = this;
    s.sample = [](void* c, uint32_t n, uint32_t, siglab_batch* out) -> siglab_status {
      *out = static_cast<DistinctCounting*>(c)->data->sample(n);
      return SIGLAB_OK;
    };
    s.size = [](void* c) -> uint64_t { return static_cast<DistinctCounting*>(c)->data->size(); };
    s.sample_distinct = [](void* c, uint32_t n, siglab_batch* out) -> siglab_status {
      auto* self = static_cast<DistinctCounting*>(c);
      ++self->distinct_calls;
      self->last_n = n;
      *out = self->data->sample(n);  // rows 0..n-1 of 64 distinct ones
      return SIGLAB_OK;
    };
    return s;
  }
};
}  // namespace

TEST_CASE("l0 comes from a batch of distinct transitions, and a held-out slice is never trained on",
          "[sig][generator][holdout]") {
  test::RecordingHost host;
  sig::SigConfig c = small_config();
  c.holdout = 0.25f;
  sig::Sig gen(c, task_spec(), 5, &host.host);
  test::FakeReplay data = linear_data();
  DistinctCounting counting{&data};
  const siglab_sampler sampler = counting.c_api();
  for (int t = 1; t <= 10; ++t) gen.train(sdk::Sampler(&sampler), t);
  CHECK(counting.distinct_calls == 1);  // the first update only
  CHECK(counting.last_n == 32);

  // The split is by content: the same rows every time, about the configured share of them.
  sig::Holdout split(0.25f, 2, 1);
  int held = 0;
  for (size_t j = 0; j < data.size(); ++j)
    held += split.held_out(&data.obs[j * 2], &data.act[j], data.reward[j], &data.next_obs[j * 2]);
  CHECK(held > 4);
  CHECK(held < 28);
  // Every level's held-out counts are reported per timestep; with reward -1 everywhere only level
  // 0 is ever true, and its count over the 10 batches of 32 is the held-out share of them.
  REQUIRE(host.scalars["sig/level0/heldout"].size() == 10);
  REQUIRE(host.scalars["sig/level1/heldout"].size() == 10);
  double truth0 = 0, truth1 = 0;
  for (double v : host.scalars["sig/level0/heldout"]) truth0 += v;
  for (double v : host.scalars["sig/level1/heldout"]) truth1 += v;
  CHECK(truth1 == 0);
  CHECK(truth0 > 0);
  CHECK(truth0 < 0.5 * 320);
  const auto l0 = nlohmann::json::parse(host.events.at(0).second);
  CHECK(l0["rim"] == "levels");
  CHECK(l0["levels"] == nlohmann::json::array({-1.0, 0.0}));
  CHECK(l0["batch"].get<int>() < 32);  // the held-out rows left the first batch
}
