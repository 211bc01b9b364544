// The CPU-time estimate of a sweep cell: counts of updates and env steps from the trainer's
// settings, costs from the table (exact, scaled between widths and batches), and the notes for what
// it had to assume or could not find.
#include <siglab/sweep/cost_estimate.hpp>

#include <catch2/catch.hpp>

#include <filesystem>

using namespace siglab;

namespace {

const nlohmann::json kCosts = nlohmann::json::parse(R"({
  "machine": "test",
  "update_ms": {"sac": {"256x256": 4.0, "64x64": 0.5}, "gqe": {"256x256": 4.0}},
  "batch": {"sac": 256, "gqe": 256},
  "window_step_ms": {"gqe": {"256x256": 0.5}},
  "env_step_us": {"lift": 100},
  "act_us": {"256x256": 2},
  "generator_ms": {"sig": {"256x256": {"train": 3.0, "imagine": 1.0}},
                   "mbpo": {"200x200": {"train": 1000.0, "imagine": 2.0, "train_every": 250}}}
})");

sweep::CellWork sac_on_lift() {
  sweep::CellWork w;
  w.algorithm = "sac";
  w.hidden = {256, 256};
  w.batch_size = 256;
  w.env = "lift";
  w.horizon = 50;
  w.total_timesteps = 10000;
  w.eval_every = 1000;
  w.eval_episodes = 2;
  return w;
}

}  // namespace

TEST_CASE("estimate: one update per timestep, env steps for training and 11 evaluations", "[sweep][estimate]") {
  const sweep::CellEstimate e = sweep::estimate(sac_on_lift(), kCosts);
  CHECK(e.updates == 10000);
  CHECK(e.update_s == Approx(40.0));
  CHECK(e.env_steps == 10000 + 11 * 2 * 50);
  CHECK(e.env_s == Approx(e.env_steps * 100e-6));
  CHECK(e.act_s == Approx((10000 + 11 * 2 * 50) * 2e-6));
  CHECK(e.generator_s == 0);
  CHECK(e.total_s() == Approx(e.update_s + e.env_s + e.act_s));
  CHECK(e.notes.empty());
}

TEST_CASE("estimate: pretraining, learning_starts, batch and width scaling, windows", "[sweep][estimate]") {
  sweep::CellWork w = sac_on_lift();
  w.pretrain_updates = 2000;
  w.learning_starts = 1000;
  w.batch_size = 512;
  CHECK(sweep::estimate(w, kCosts).update_s == Approx((9000 + 2000) * 8.0 / 1e3));
  w.batch_size = 256;
  w.hidden = {128, 128};  // nearest listed by multiply-adds: 64x64 (18,432 vs 5,120 and 69,632)
  const sweep::CellEstimate scaled = sweep::estimate(w, kCosts);
  CHECK(scaled.update_s == Approx(11000 * 0.5 * (2048.0 + 16384) / (1024.0 + 4096) / 1e3));
  REQUIRE(!scaled.notes.empty());
  CHECK_THAT(scaled.notes.front(), Catch::Contains("scaled from 64x64"));
  w = sac_on_lift();
  w.algorithm = "gqe";
  w.seq_len = 32;
  CHECK(sweep::estimate(w, kCosts).update_s == Approx(10000 * (4.0 + 31 * 0.5) / 1e3));
}

TEST_CASE("estimate: the switch schedule, demos, the generator and its train_every", "[sweep][estimate]") {
  sweep::CellWork w = sac_on_lift();
  w.switch_mode = "fixed";
  w.switch_at = 4000;
  w.f_less = 0.01;
  w.demo_episodes = 20;
  CHECK(sweep::estimate(w, kCosts).env_steps == Approx(4000 + 6000 * 0.01 + (11 * 2 + 20) * 50));
  w.switch_mode = "adaptive";
  const sweep::CellEstimate adaptive = sweep::estimate(w, kCosts);
  CHECK(adaptive.env_steps == Approx(10000 + (11 * 2 + 20) * 50));
  CHECK_THAT(adaptive.notes.front(), Catch::Contains("adaptive switch"));
  w.generator = "sig";
  w.generator_hidden = {256, 256};
  CHECK(sweep::estimate(w, kCosts).generator_s == Approx(10000 * 4.0 / 1e3));
  w.generator_train_every = 2;
  CHECK(sweep::estimate(w, kCosts).generator_s == Approx(10000 * 2.5 / 1e3));
}

TEST_CASE("estimate: a generator's own cadence and the policy updates it asks for", "[sweep][estimate]") {
  sweep::CellWork w = sac_on_lift();
  w.generator = "mbpo";
  w.generator_hidden = {200, 200};
  // Not set in the cell: the table's cadence (a retrain every 250 timesteps), rollouts every one.
  CHECK(sweep::estimate(w, kCosts).generator_s == Approx(10000 * (1000.0 / 250 + 2.0) / 1e3));
  w.generator_train_every = 1000;
  CHECK(sweep::estimate(w, kCosts).generator_s == Approx(10000 * (1000.0 / 1000 + 2.0) / 1e3));
  const double one = sweep::estimate(w, kCosts).update_s;
  w.updates_per_step = 20;
  const sweep::CellEstimate twenty = sweep::estimate(w, kCosts);
  CHECK(twenty.updates == Approx(10000 * 20));
  CHECK(twenty.update_s == Approx(20 * one));
  w.pretrain_updates = 500;  // pretraining is not multiplied
  CHECK(sweep::estimate(w, kCosts).updates == Approx(10000 * 20 + 500));
}

TEST_CASE("estimate: what the table lacks counts as 0 and is noted, and the built-in table parses", "[sweep][estimate]") {
  sweep::CellWork w = sac_on_lift();
  w.algorithm = "ppo";
  w.env = "cartpole";
  const sweep::CellEstimate e = sweep::estimate(w, kCosts);
  CHECK(e.update_s == 0);
  CHECK(e.env_s == 0);
  CHECK(e.notes.size() == 2);
  const nlohmann::json& builtin = sweep::builtin_costs();
  for (const char* algo : {"sac", "td3", "gqe", "oefd", "cql"}) CHECK(builtin.at("update_ms").contains(algo));
  CHECK(sweep::estimate(sac_on_lift(), builtin).total_s() > 0);
  CHECK(sweep::format_cpu_time(7200) == "2.00 CPU h");
  CHECK(sweep::format_cpu_time(90) == "1.5 CPU min");
  CHECK(sweep::format_cpu_time(12) == "12 CPU s");
}

TEST_CASE("estimate: entries at the task's obs/act, the nearest one where the task's own is missing",
          "[sweep][estimate]") {
  const nlohmann::json costs = nlohmann::json::parse(R"({
    "machine": "test", "dims": "2/2", "env_step_us": {"navigation": 0.1},
    "update_ms": {"sac": {"64x64": 0.3, "64x64@42/7": 0.5}},
    "act_us": {"64x64": 2},
    "generator_ms": {"sig": {"64x64": {"train": 0.2, "imagine": 0.1}, "64x64@42/7": {"train": 0.4, "imagine": 0.05}}}
  })");
  sweep::CellWork w = sac_on_lift();
  w.hidden = w.generator_hidden = {64, 64};
  w.generator = "sig";
  w.env = "navigation";
  w.learning_starts = 0;
  auto per_update_ms = [&](const sweep::CellEstimate& e) { return e.update_s * 1e3 / e.updates; };
  SECTION("the task's dims unknown: the plain entries, as before") {
    const sweep::CellEstimate e = sweep::estimate(w, costs);
    CHECK(per_update_ms(e) == Approx(0.3));
    CHECK(e.generator_s == Approx(10000 * (0.2 + 0.1) / 1e3));
  }
  SECTION("a task at the plain entries' dims") {
    w.obs_dim = w.act_dim = 2;
    const sweep::CellEstimate e = sweep::estimate(w, costs);
    CHECK(per_update_ms(e) == Approx(0.3));
    CHECK(e.notes.empty());
  }
  SECTION("Lift's 42/7: its own entries") {
    w.obs_dim = 42;
    w.act_dim = 7;
    const sweep::CellEstimate e = sweep::estimate(w, costs);
    CHECK(per_update_ms(e) == Approx(0.5));
    CHECK(e.generator_s == Approx(10000 * (0.4 + 0.05) / 1e3));
    CHECK(e.notes.size() == 1);  // acting has only the 2/2 figure
    CHECK_THAT(e.notes.at(0), Catch::Contains("acting for obs/act 42/7 taken from the figure at 2/2"));
  }
  SECTION("Door's 46/7: the nearest, 42/7, and a note") {
    w.obs_dim = 46;
    w.act_dim = 7;
    const sweep::CellEstimate e = sweep::estimate(w, costs);
    CHECK(per_update_ms(e) == Approx(0.5));
    bool noted = false;
    for (const auto& n : e.notes) noted |= n.find("update of sac for obs/act 46/7 taken from the figure at 42/7") != std::string::npos;
    CHECK(noted);
  }
}

TEST_CASE("every cost table in experiments/costs loads and prices the tasks, algorithms and SIG it lists",
          "[sweep][estimate]") {
  int tables = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SIGLAB_TEST_SOURCE_DIR) + "/experiments/costs")) {
    if (entry.path().extension() != ".json") continue;
    INFO(entry.path().string());
    ++tables;
    const nlohmann::json costs = sweep::load_costs(entry.path().string());
    CHECK(!costs.value("machine", "").empty());  // whose figures these are
    for (const char* algo : {"sac", "td3", "gqe", "oefd", "cql"}) CHECK(costs.at("update_ms").contains(algo));
    for (const char* task : {"navigation", "lift", "door", "push", "extraction"}) CHECK(costs.at("env_step_us").contains(task));
    // SAC + SIG on Lift at the reduced sweeps' 64/64: every entry found, nothing scaled or missing.
    sweep::CellWork w = sac_on_lift();
    w.hidden = w.generator_hidden = {64, 64};
    w.generator = "sig";
    const sweep::CellEstimate e = sweep::estimate(w, costs);
    CHECK(e.notes.empty());
    CHECK(e.update_s > 0);
    CHECK(e.env_s > 0);
    CHECK(e.generator_s > 0);
  }
  CHECK(tables >= 1);
}
