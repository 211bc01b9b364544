// The paper's questions as views, checked against numbers worked out by hand on a small grid.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include "db_test_support.hpp"

using namespace siglab::db;
using siglab::db::test::TempDir;

namespace {

struct SyntheticRun {
  std::string env = "lift";
  std::string generator = "none";
  std::string switch_mode = "never";
  uint64_t seed = 1;
  std::vector<double> success_by_round;  // eval rounds at t = 100, 200, ...; 4 episodes each
  int64_t final_env_steps = 1000;
  std::optional<int64_t> switch_at = std::nullopt;  // timestep of the 'switch' event
  RunStatus status = RunStatus::Finished;
  std::optional<bool> mcac = std::nullopt;  // algorithm.config.mcac in the stored config
  std::optional<bool> avm = std::nullopt;   // generator.config.avm
};

// Writes one run: 4 eval episodes per round, a fraction `success` of them successful; env_steps
// grow 1:1 with t until the switch, and the run ends with final_env_steps.
int64_t write_run(Database& db, const SyntheticRun& s) {
  RunInfo info = test::sample_info("grid");
  info.env = s.env;
  info.generator = s.generator;
  info.switch_mode = s.switch_mode;
  info.seed = s.seed;
  // runs.mcac and runs.avm are read from the stored config, as siglab run stores it.
  auto flag = [](std::optional<bool> b) { return b ? (*b ? "true" : "false") : "null"; };
  info.config_json = std::string(R"({"algorithm":{"name":"sac","config":{"mcac":)") + flag(s.mcac) +
                     R"(}},"generator":{"config":{"avm":)" + flag(s.avm) + "}}}";
  RunWriter w(db, info);
  for (size_t i = 0; i < s.success_by_round.size(); ++i) {
    const int64_t t = 100 * static_cast<int64_t>(i + 1);
    const int n_success = static_cast<int>(std::lround(s.success_by_round[i] * 4));
    for (int e = 0; e < 4; ++e) w.episode(t, t, EpisodeKind::Eval, -10.0 * e, 50, e < n_success);
    if (s.switch_at && *s.switch_at == t) w.event(t, t, "switch", R"({"mu":0.1})");
    w.flush(t);
  }
  w.finish(s.status, "", s.final_env_steps);
  return w.run_id();
}

}  // namespace

TEST_CASE("v_eval: one row per eval round with mean, std, success rate and count", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("e.db"));
  const auto id = write_run(db, {.success_by_round = {0.5, 1.0}});
  auto r = test::rows(db, "SELECT eval_round, timestep, env_steps, mean_return, round(std_return, 6), "
                          "success_rate, n_episodes FROM v_eval WHERE run_id = " +
                              std::to_string(id) + " ORDER BY eval_round");
  // returns 0, -10, -20, -30: mean -15, population std sqrt(125) = 11.18034.
  CHECK(r == std::vector<std::vector<std::string>>{{"1", "100", "100", "-15.0", "11.18034", "0.5", "4"},
                                                   {"2", "200", "200", "-15.0", "11.18034", "1.0", "4"}});
}

TEST_CASE("steps to threshold, reduction ratio and switch ablation on a synthetic grid", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("grid.db"));
  // lift: baselines reach 0.8 at t=400 and t=500 and interact every step (kappa0 = 1000).
  const auto b1 = write_run(db, {.seed = 1, .success_by_round = {0, 0.5, 0.75, 1, 1}});
  write_run(db, {.seed = 2, .success_by_round = {0, 0.25, 0.5, 0.75, 1}});
  // SIG adaptive: switches at t=200 / t=300, reaches 0.8 at t=200 / t=400, kappa1 = 600 / 400.
  const auto a1 = write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = 1,
                                 .success_by_round = {0.5, 1, 1}, .final_env_steps = 600,
                                 .switch_at = 200});
  write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = 2,
                 .success_by_round = {0, 0.5, 0.75, 1}, .final_env_steps = 400, .switch_at = 300});
  // A failed adaptive run is left out of every paper view.
  write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = 3,
                 .success_by_round = {1}, .final_env_steps = 10, .switch_at = 100,
                 .status = RunStatus::Failed});
  // SIG fixed: switch at t=500, kappa1 = 700; one seed, reaches at t=400.
  write_run(db, {.generator = "sig", .switch_mode = "fixed", .seed = 1,
                 .success_by_round = {0, 0, 0.5, 1, 1}, .final_env_steps = 700, .switch_at = 500});
  // door: the baseline never reaches its 0.5 threshold (delta N/A); SIG does.
  db.exec("INSERT INTO task_thresholds(env, success_threshold) VALUES ('door', 0.5)");
  write_run(db, {.env = "door", .seed = 1, .success_by_round = {0, 0.25, 0.25}});
  const auto d1 = write_run(db, {.env = "door", .generator = "sig", .switch_mode = "adaptive",
                                 .seed = 1, .success_by_round = {0.25, 0.5},
                                 .final_env_steps = 800, .switch_at = 200});

  SECTION("v_steps_to_threshold") {
    auto st = [&](int64_t id) {
      return test::rows(db, "SELECT threshold, timestep, env_steps, reached, n_eval_rounds FROM "
                            "v_steps_to_threshold WHERE run_id = " + std::to_string(id))[0];
    };
    CHECK(st(b1) == std::vector<std::string>{"0.8", "400", "400", "1", "5"});  // 0.75 < 0.8
    CHECK(st(a1) == std::vector<std::string>{"0.8", "200", "200", "1", "3"});
    CHECK(st(d1) == std::vector<std::string>{"0.5", "200", "200", "1", "2"});
    CHECK(test::integer(db, "SELECT count(*) FROM v_steps_to_threshold WHERE reached = 0") == 1);
    CHECK(test::text(db, "SELECT timestep FROM v_steps_to_threshold WHERE reached = 0") == "NULL");
  }

  SECTION("v_env_steps") {
    CHECK(test::rows(db, "SELECT env_steps, switch_timestep, switch_env_steps FROM v_env_steps "
                         "WHERE run_id = " + std::to_string(a1)) ==
          std::vector<std::vector<std::string>>{{"600", "200", "200"}});
    CHECK(test::text(db, "SELECT switch_timestep FROM v_env_steps WHERE run_id = " +
                             std::to_string(b1)) == "NULL");
  }

  SECTION("v_reduction_ratio: delta = (k0 - k1) / k0 against generator none, switch never") {
    auto r = test::rows(db, "SELECT env, generator, switch_mode, k0, k1, delta, n0, n0_success, n1, "
                            "n1_success FROM v_reduction_ratio ORDER BY env, switch_mode");
    CHECK(r == std::vector<std::vector<std::string>>{
                   {"door", "sig", "adaptive", "NULL", "800.0", "NULL", "1", "0", "1", "1"},
                   {"lift", "sig", "adaptive", "1000.0", "500.0", "0.5", "2", "2", "2", "2"},
                   {"lift", "sig", "fixed", "1000.0", "700.0", "0.3", "2", "2", "1", "1"}});
  }

  SECTION("v_switch_ablation: fixed and adaptive side by side") {
    auto r = test::rows(db, "SELECT env, generator, fixed_n, fixed_switch_timestep, fixed_env_steps, "
                            "fixed_success_rate, fixed_env_steps_to_threshold, adaptive_n, "
                            "adaptive_switch_timestep, adaptive_env_steps, adaptive_success_rate, "
                            "adaptive_env_steps_to_threshold, adaptive_no_switch "
                            "FROM v_switch_ablation ORDER BY env");
    CHECK(r == std::vector<std::vector<std::string>>{
                   {"door", "sig", "0", "NULL", "NULL", "NULL", "NULL", "1", "200.0", "800.0",
                    "1.0", "200.0", "0"},
                   {"lift", "sig", "1", "500.0", "700.0", "1.0", "400.0", "2", "250.0", "500.0",
                    "1.0", "300.0", "0"}});
  }

  SECTION("v_curve: mean and standard error over seeds") {
    // lift baselines at t=200: success 0.5 and 0.25 -> mean 0.375, se = |0.5-0.25|/2 = 0.125.
    auto r = test::rows(db, "SELECT n_seeds, mean_success, round(stderr_success, 9) FROM v_curve "
                            "WHERE env = 'lift' AND generator = 'none' AND timestep = 200");
    CHECK(r == std::vector<std::vector<std::string>>{{"2", "0.375", "0.125"}});
  }

  SECTION("the paper views answer from JOINs, not per-run subqueries") {
    // EXPLAIN QUERY PLAN lists a CORRELATED subquery if one crept in.
    for (const char* v : {"v_eval", "v_env_steps", "v_steps_to_threshold", "v_reduction_ratio",
                          "v_switch_ablation", "v_curve", "run_status", "scalars"}) {
      INFO(v);
      for (const auto& row : test::rows(db, std::string("EXPLAIN QUERY PLAN SELECT * FROM ") + v)) {
        CHECK_THAT(row.back(), !Catch::Contains("CORRELATED"));
      }
    }
  }
}

TEST_CASE("MCAC and AVM variants are separate rows, each against its own baseline", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("variants.db"));
  // SAC baseline (kappa 1000) and SAC+MCAC ("SM") baseline (kappa 800), two seeds each.
  for (uint64_t seed : {1, 2}) {
    write_run(db, {.seed = seed, .success_by_round = {1}, .final_env_steps = 1000, .mcac = false});
    write_run(db, {.seed = seed, .success_by_round = {1}, .final_env_steps = 800, .mcac = true});
  }
  // SM + SIG with AVM: kappa 400 and 600 (mean 500, se 100); without AVM: 600 and one failure.
  write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = 1, .success_by_round = {0, 1},
                 .final_env_steps = 400, .switch_at = 100, .mcac = true, .avm = true});
  write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = 2, .success_by_round = {0, 0, 1},
                 .final_env_steps = 600, .switch_at = 100, .mcac = true, .avm = true});
  write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = 1, .success_by_round = {0, 0, 0, 1},
                 .final_env_steps = 600, .switch_at = 100, .mcac = true, .avm = false});
  write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = 2, .success_by_round = {0, 0},
                 .final_env_steps = 900, .switch_at = 100, .mcac = true, .avm = false});
  // door: a SIG run whose experiment has no door baseline at all.
  write_run(db, {.env = "door", .generator = "sig", .switch_mode = "adaptive", .seed = 1,
                 .success_by_round = {1}, .final_env_steps = 300, .switch_at = 100, .mcac = true, .avm = true});

  SECTION("v_reduction_ratio: delta against the baseline with the same mcac") {
    auto r = test::rows(db, "SELECT env, mcac, avm, k0, k1, round(delta, 6), n1, n1_success, round(k0_se, 6), "
                            "round(k1_se, 6) FROM v_reduction_ratio ORDER BY env, avm DESC");
    CHECK(r == std::vector<std::vector<std::string>>{
                   // no baseline in this experiment: listed, delta not reported
                   {"door", "1", "1", "NULL", "300.0", "NULL", "1", "1", "NULL", "NULL"},
                   // (800 - 500) / 800; k1 over the two successful seeds, se = |400-600|/2
                   {"lift", "1", "1", "800.0", "500.0", "0.375", "2", "2", "0.0", "100.0"},
                   // without AVM only one seed reached the threshold: kappa 600, no se
                   {"lift", "1", "0", "800.0", "600.0", "0.25", "2", "1", "0.0", "NULL"}});
  }

  SECTION("v_avm_ablation: with and without AVM side by side") {
    auto r = test::rows(db, "SELECT env, mcac, with_n, with_success, with_kappa, with_env_steps_to_threshold, "
                            "round(with_env_steps_to_threshold_se, 6), without_n, without_success, "
                            "without_kappa, without_env_steps_to_threshold FROM v_avm_ablation ORDER BY env");
    CHECK(r == std::vector<std::vector<std::string>>{
                   {"door", "1", "1", "1", "300.0", "100.0", "NULL", "0", "0", "NULL", "NULL"},
                   // steps to threshold: 200 and 300 with AVM (se 50); 400 and never without
                   {"lift", "1", "2", "2", "500.0", "250.0", "50.0", "2", "1", "600.0", "400.0"}});
  }

  SECTION("v_curve and v_switch_ablation keep the variants apart") {
    CHECK(test::integer(db, "SELECT count(*) FROM v_curve WHERE env = 'lift' AND generator = 'none' "
                            "AND timestep = 100") == 2);  // SAC and SM
    CHECK(test::rows(db, "SELECT avm, adaptive_n FROM v_switch_ablation WHERE env = 'lift' ORDER BY avm") ==
          std::vector<std::vector<std::string>>{{"0", "2"}, {"1", "2"}});
  }
}

TEST_CASE("experiments/table2.sql reports delta, and N/A where the baseline never succeeds", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("table2.db"));
  // lift: baseline kappa 1000 (both seeds succeed), SIG kappa 600 -> 40.00%.
  // door: the baseline never reaches the threshold -> N/A, though SIG does.
  for (uint64_t seed : {1, 2}) {
    write_run(db, {.seed = seed, .success_by_round = {0, 1}, .final_env_steps = 1000, .mcac = false});
    write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = seed, .success_by_round = {1},
                   .final_env_steps = 600, .switch_at = 100, .mcac = false, .avm = true});
    write_run(db, {.env = "door", .seed = seed, .success_by_round = {0, 0.5}, .final_env_steps = 1000,
                   .mcac = false});
    write_run(db, {.env = "door", .generator = "sig", .switch_mode = "adaptive", .seed = seed,
                   .success_by_round = {1}, .final_env_steps = 500, .switch_at = 100, .mcac = false, .avm = true});
  }
  db.exec("UPDATE experiments SET name = 'table2'");
  std::ifstream f(std::string(SIGLAB_TEST_SOURCE_DIR) + "/experiments/table2.sql");
  REQUIRE(f);
  const std::string sql((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  auto r = test::rows(db, sql);
  CHECK(r == std::vector<std::vector<std::string>>{
                 {"sac", "door", "sig", "adaptive", "NULL", "NULL", "500.0", "0.0", "N/A", "0/2", "2/2"},
                 {"sac", "lift", "sig", "adaptive", "1000.0", "0.0", "600.0", "0.0", "40.00%", "2/2", "2/2"}});
}

TEST_CASE("every ready query in experiments/ runs on a fresh database", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("q.db"));
  for (const auto& e : std::filesystem::directory_iterator(std::string(SIGLAB_TEST_SOURCE_DIR) + "/experiments")) {
    if (e.path().extension() != ".sql") continue;
    INFO(e.path().string());
    std::ifstream f(e.path());
    const std::string sql((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    CHECK_NOTHROW(test::rows(db, sql));
  }
}

TEST_CASE("delta is N/A unless both sides reached the threshold: a SIG side that never did", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("na.db"));
  write_run(db, {.env = "navigation", .seed = 1, .success_by_round = {0.5, 1.0}});
  // SIG switched early and saved env steps, but never succeeded: its saving means nothing.
  write_run(db, {.env = "navigation", .generator = "sig", .switch_mode = "adaptive", .seed = 1,
                 .success_by_round = {0.0, 0.25}, .final_env_steps = 300, .switch_at = 100});
  CHECK(test::rows(db, "SELECT k0, k1, delta, n0_success, n1_success FROM v_reduction_ratio") ==
        std::vector<std::vector<std::string>>{{"1000.0", "NULL", "NULL", "1", "0"}});
}

TEST_CASE("v_sig_levels and v_sig_imagination turn SIG's per-step counts into shares, recall, precision",
          "[db][sig]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("lv.db"));
  RunInfo info = test::sample_info("sig");
  info.generator = "sig";
  RunWriter w(db, info);
  w.event(1, 1, "l0", R"({"l0": 3.0, "levels": [-100.0, -1.0, 0.0]})");
  // Period means per timestep, as the trainer stores them (log point t = 1000).
  const std::vector<std::pair<std::string, double>> values = {
      {"sig/level0/imagined", 0.2}, {"sig/level1/imagined", 1.6}, {"sig/level2/imagined", 0.2},
      {"sig/level0/heldout", 0.5},  {"sig/level0/predicted", 0.4}, {"sig/level0/correct", 0.4},
      {"sig/level1/heldout", 20.0}, {"sig/level1/predicted", 20.0}, {"sig/level1/correct", 19.8},
      {"sig/level2/heldout", 0.5},  {"sig/level2/predicted", 0.0}, {"sig/level2/correct", 0.0},
      {"sig/imagined_trajectories", 0.1}, {"sig/terminal", 0.02}, {"sig/rejected_uncertain", 0.3},
      {"sig/rejected_nonfinite", 0.0}, {"sig/rejected_out_of_bounds", 0.0}};
  for (const auto& [k, v] : values) w.scalar(1000, 900, k, v);
  w.finish(RunStatus::Finished, "", 900);
  CHECK(test::rows(db, "SELECT level, reward, round(imagined_share, 3), round(recall, 3), round(precision, 3) "
                       "FROM v_sig_levels ORDER BY level") ==
        std::vector<std::vector<std::string>>{{"0", "-100.0", "0.1", "0.8", "1.0"},
                                              {"1", "-1.0", "0.8", "0.99", "0.99"},
                                              {"2", "0.0", "0.1", "0.0", "NULL"}});  // never predicted
  CHECK(test::rows(db, "SELECT round(terminal_share, 3), round(rejected_share, 3) FROM v_sig_imagination") ==
        std::vector<std::vector<std::string>>{{"0.2", "0.75"}});
}

TEST_CASE("the ready queries print delta as N/A, never as 0, where a side never reached the threshold", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("na.db"));
  write_run(db, {.env = "navigation", .seed = 1, .success_by_round = {0.0, 0.25}});  // baseline never reaches
  write_run(db, {.env = "navigation", .generator = "sig", .switch_mode = "adaptive", .seed = 1,
                 .success_by_round = {0.5, 1.0}, .final_env_steps = 300, .switch_at = 100});
  for (const char* file : {"table2.sql", "switch_ablation.sql"}) {
    INFO(file);
    std::ifstream f(std::string(SIGLAB_TEST_SOURCE_DIR) + "/experiments/" + file);
    std::string sql((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    // Run them over this grid whatever experiment name they filter on.
    for (const char* name : {"'switch-ablation'", "'table2'"})
      for (size_t at = sql.find(name); at != std::string::npos; at = sql.find(name)) sql.replace(at, std::string(name).size(), "'grid'");
    const auto rows = test::rows(db, sql);
    REQUIRE_FALSE(rows.empty());
    for (const auto& row : rows)
      for (const auto& cell : row) CHECK(cell.find("0.00%") == std::string::npos);
  }
}
