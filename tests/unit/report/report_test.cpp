// siglab report on a synthetic database with known values: the HTML tables equal the views, the
// curves equal v_curve, the aggregates equal a direct computation, and every section copes with
// missing data.
#include <catch2/catch.hpp>

#include "html_scan.hpp"
#include "process.hpp"
#include "sqlite_rows.hpp"
#include "synthetic_db.hpp"

#include <siglab/report/report.hpp>
#include <siglab/report/stats.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace siglab;
using test::Rows;

namespace {

struct Built {
  report::ReportData data;
  report::Report report;
  std::string html;
};

Built build(const std::string& path, report::Options o = {}) {
  auto db = db::Database::open(path, db::OpenMode::ReadOnly);
  Built b{report::load(db, o.experiment), {}, {}};
  b.report = report::build_report(b.data, o);
  b.html = report::render_html(b.data, o, b.report);
  return b;
}

std::string grid_db(const test::TempDir& dir) {
  const std::string path = dir.file("grid.db");
  auto db = db::Database::open(path);
  test::write_grid(db);
  return path;
}

// CSV rows (no quoted commas in these tables).
Rows read_csv(const std::string& path) {
  Rows rows;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    auto& row = rows.emplace_back();
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(cell);
    if (!line.empty() && line.back() == ',') row.emplace_back();
  }
  return rows;
}

}  // namespace

TEST_CASE("report: the reduction-ratio table equals v_reduction_ratio, with the hand-worked numbers",
          "[report]") {
  test::TempDir dir("report");
  const auto path = grid_db(dir);
  const auto b = build(path);
  const Rows sql = test::query(path, R"(
    SELECT experiment, algorithm, env, generator, switch_mode, CASE WHEN mcac IS NULL THEN 'N/A' ELSE mcac END,
           CASE WHEN avm IS NULL THEN 'N/A' ELSE avm END,
           CASE WHEN k0 IS NULL THEN 'N/A' ELSE printf('%.1f', k0) END,
           CASE WHEN k1 IS NULL THEN 'N/A' ELSE printf('%.1f', k1) END,
           CASE WHEN delta IS NULL THEN 'N/A' ELSE printf('%.2f%%', 100 * delta) END,
           n0, n0_success, n1, n1_success,
           CASE WHEN env_steps_to_threshold0 IS NULL THEN 'N/A' ELSE printf('%.1f', env_steps_to_threshold0) END,
           CASE WHEN env_steps_to_threshold1 IS NULL THEN 'N/A' ELSE printf('%.1f', env_steps_to_threshold1) END
    FROM v_reduction_ratio ORDER BY experiment, algorithm, env, generator, switch_mode, mcac, avm DESC)");
  CHECK(test::table_rows(b.html, "reduction_ratio") == sql);
  // The views split SIG with and without AVM (and MCAC variants): lift adaptive has both.
  REQUIRE(sql.size() == 4);
  CHECK(sql[0] == std::vector<std::string>{"syn", "sac", "door", "sig", "adaptive", "N/A", "1", "N/A", "200.0", "N/A",
                                           "1", "0", "1", "1", "N/A", "150.0"});
  CHECK(sql[1][9] == "45.00%");  // AVM on
  CHECK(sql[2][9] == "30.00%");  // w/o AVM
  CHECK(sql[3][9] == "20.00%");  // fixed switch

  // The paper's layout: k0, then k1 and delta per treatment, a column per task.
  CHECK(test::table_rows(b.html, "table2") ==
        Rows{{"sac", "N/A", "500"},
             {"sac + sig (fixed)", "N/A", "400"},
             {"delta", "N/A", "20.00%"},
             {"sac + sig (adaptive)", "200", "275"},
             {"delta", "N/A", "45.00%"},
             {"sac + sig (adaptive, w/o AVM)", "N/A", "350"},
             {"delta", "N/A", "30.00%"}});
}

TEST_CASE("report: the switch ablation equals v_switch_ablation, the AVM ablation splits by the flag", "[report]") {
  test::TempDir dir("report");
  const auto path = grid_db(dir);
  const auto b = build(path);
  auto f1 = [](const char* c) {
    return std::string("CASE WHEN ") + c + " IS NULL THEN 'N/A' ELSE printf('%.1f', " + c + ") END";
  };
  auto pct = [](const char* c) {
    return std::string("CASE WHEN ") + c + " IS NULL THEN 'N/A' ELSE printf('%.1f%%', 100 * " + c + ") END";
  };
  std::string cols;
  for (const std::string side : {"fixed", "adaptive"})
    cols += ", " + side + "_n, " + f1((side + "_switch_timestep").c_str()) + ", " + f1((side + "_env_steps").c_str()) +
            ", " + pct((side + "_success_rate").c_str()) + ", " + f1((side + "_env_steps_to_threshold").c_str()) +
            ", " + side + "_no_switch";
  const Rows sql = test::query(path, "SELECT experiment, algorithm, env, generator, CASE WHEN mcac IS NULL THEN 'N/A' ELSE mcac END, "
                                     "CASE WHEN avm IS NULL THEN 'N/A' ELSE avm END" + cols +
                                         " FROM v_switch_ablation ORDER BY experiment, algorithm, env, generator, mcac, avm DESC");
  CHECK(test::table_rows(b.html, "switch_ablation") == sql);
  // The view splits by the AVM flag: lift with AVM (one fixed run, two adaptive) and without.
  REQUIRE(sql.size() == 3);
  CHECK(sql[1][5] == "1");       // lift with AVM
  CHECK(sql[1][6] == "1");       // one fixed run
  CHECK(sql[1][7] == "250.0");   // switched at 250
  CHECK(sql[1][12] == "2");      // two adaptive runs with AVM
  CHECK(sql[2][5] == "0");       // lift without AVM
  CHECK(sql[2][12] == "1");      // one adaptive run without AVM

  const Rows avm = test::table_rows(b.html, "avm_ablation");
  // lift adaptive: with AVM kappa (300 + 250) / 2, without 350; the failed run is left out.
  CHECK(avm == Rows{{"syn", "sac", "door", "sig", "adaptive", "with", "1", "1", "200.0", "150.0", "150.0"},
                    {"syn", "sac", "lift", "sig", "adaptive", "without", "1", "1", "350.0", "250.0", "250.0"},
                    {"syn", "sac", "lift", "sig", "adaptive", "with", "2", "2", "275.0", "250.0", "250.0"},
                    {"syn", "sac", "lift", "sig", "fixed", "with", "1", "1", "400.0", "250.0", "250.0"}});
}

TEST_CASE("report: unsmoothed curves equal v_curve, smoothing changes them", "[report]") {
  test::TempDir dir("report");
  const auto path = grid_db(dir);
  const auto b = build(path);
  const auto files = report::write_csv(b.report, dir.file("csv"));
  CHECK(std::filesystem::exists(dir.file("csv/curves.csv")));
  CHECK(std::filesystem::exists(dir.file("csv/table2.csv")));
  CHECK(std::filesystem::exists(dir.file("csv/iqm_success.csv")));
  CHECK(files.size() == b.report.tables.size());
  const Rows csv = read_csv(dir.file("csv/curves.csv"));
  REQUIRE(csv[0] == std::vector<std::string>{"env", "group", "metric", "timestep", "n", "mean", "stderr"});
  int compared = 0;
  for (const auto& [label, generator, mode, avm] :
       {std::tuple{"sac", "none", "never", ""}, std::tuple{"sac + sig (fixed)", "sig", "fixed", ""}}) {
    const Rows view = test::query(path, std::string("SELECT timestep, n_seeds, mean_success, stderr_success, "
                                                    "mean_return, stderr_return FROM v_curve WHERE env = 'lift' "
                                                    "AND generator = '") + generator + "' AND switch_mode = '" +
                                            mode + "' ORDER BY timestep");
    REQUIRE(!view.empty());
    for (const auto& v : view)
      for (const auto& row : csv) {
        if (row[0] != "lift" || row[1] != label || row[3] != v[0]) continue;
        const bool success = row[2] == "success_rate";
        if (!success && row[2] != "mean_return") continue;
        CHECK(row[4] == v[1]);
        CHECK(std::stod(row[5]) == Catch::Detail::Approx(std::stod(v[success ? 2 : 4])).epsilon(1e-12));
        if (v[success ? 3 : 5] == "NULL") CHECK(row[6].empty());
        else CHECK(std::stod(row[6]) == Catch::Detail::Approx(std::stod(v[success ? 3 : 5])).epsilon(1e-12));
        ++compared;
      }
  }
  CHECK(compared == 20);  // 5 rounds x 2 metrics x 2 groups

  report::Options smooth;
  smooth.smooth = 0.6;
  const auto s = build(path, smooth);
  CHECK(s.html.find("weight 0.600") != std::string::npos);
  CHECK(s.html != b.html);
}

TEST_CASE("report: IQM, its bootstrap interval and the profile match a direct computation", "[report]") {
  test::TempDir dir("report");
  const auto path = grid_db(dir);
  report::Options o;
  o.resamples = 500;
  o.seed = 99;
  const auto b = build(path, o);
  const Rows iqm = test::table_rows(b.html, "iqm_success");
  // Baseline: final success 1, 1 on lift (the stale run is not finished) and 0.25 on door.
  const report::Strata base = {{0.25}, {1.0, 1.0}};
  const auto ci = report::bootstrap_interval(base, report::iqm, 500, 99);
  CHECK(ci.point == Catch::Detail::Approx(0.75));
  REQUIRE(!iqm.empty());
  CHECK(iqm[0] == std::vector<std::string>{"sac", "2", "3", "0.750", report::fixed(ci.lo, 3), report::fixed(ci.hi, 3),
                                           "0.750"});
  CHECK(ci.lo <= ci.point);
  CHECK(ci.hi >= ci.point);
  // The same seed, the same aggregates (the run list is left out: a stale run's heartbeat age grows).
  auto aggregate_html = [](const Built& x) {
    for (const auto& s : x.report.sections)
      if (s.id == "aggregate") return s.body;
    return std::string();
  };
  CHECK(!aggregate_html(b).empty());
  CHECK(aggregate_html(build(path, o)) == aggregate_html(b));
  CHECK(b.html.find("seed 99") != std::string::npos);
  CHECK(b.html.find("Performance profile: final success rate") != std::string::npos);
}

TEST_CASE("report: runs with status (stale, failed), escaped text, config differences, compute split",
          "[report]") {
  test::TempDir dir("report");
  const auto path = grid_db(dir);
  const auto b = build(path);
  const Rows runs = test::table_rows(b.html, "runs");
  REQUIRE(runs.size() == 10);
  CHECK(runs[6][8] == "failed");
  CHECK(runs[6][14] == "NaN in <L_ssg> & co");
  CHECK(b.html.find("NaN in &lt;L_ssg&gt; &amp; co") != std::string::npos);
  CHECK(runs[7][8] == "stale");
  CHECK(std::stod(runs[7][13]) >= 3600);

  const Rows diff = test::table_rows(b.html, "config_diff");
  std::vector<std::string> keys;
  for (const auto& r : diff) keys.push_back(r[0]);
  CHECK(std::find(keys.begin(), keys.end(), "generator.config.avm") != keys.end());
  CHECK(std::find(keys.begin(), keys.end(), "trainer.schedule.mode") != keys.end());
  CHECK(std::find(keys.begin(), keys.end(), "algorithm.config.lr") == keys.end());  // the same everywhere
  for (const auto& r : diff)
    if (r[0] == "generator.config.avm") CHECK(r[1] == "absent");  // the baseline has no generator

  const Rows timings = test::table_rows(b.html, "timings");
  REQUIRE(!timings.empty());
  // Baseline group (four runs, both envs): env 1, update 3, eval 0.5 seconds per run, total 4.5;
  // no run recorded the cpu timing.
  CHECK(timings[0] == std::vector<std::string>{"sac", "4", "1.000", "0.000", "0.000", "3.000", "0.500", "4.500",
                                               "22.2%", "0.0%", "0.0%", "66.7%", "11.1%", "N/A"});
}

TEST_CASE("report: SIG's losses with the eps and tau lines from the config", "[report]") {
  test::TempDir dir("report");
  const auto b = build(grid_db(dir));
  CHECK(b.html.find("lift / sac + sig (adaptive): L_ssg") != std::string::npos);
  CHECK(b.html.find("eps = 0.700") != std::string::npos);
  CHECK(b.html.find("tau = 0.100") != std::string::npos);
  CHECK(b.html.find("mu_t (running mean)") != std::string::npos);
}

TEST_CASE("report: the SIG plugin's key names (sig/l_ssg, sig/mu, sig/sigma, use_avm) read as the spec's",
          "[report]") {
  test::TempDir dir("report");
  const std::string path = dir.file("plugin.db");
  {
    auto db = db::Database::open(path);
    test::write_run(db, {.generator = "sig", .switch_mode = "adaptive", .avm = 0, .success = {0, 1},
                         .switch_at = 150, .losses = true, .plugin_names = true});
  }
  const auto b = build(path);
  const auto& series = b.data.scalars.at(b.data.runs.at(0).run_id);
  REQUIRE(series.count("L_ssg"));
  CHECK(series.at("L_ssg").size() == 2);
  CHECK(series.at("L_ssg")[1].value == Catch::Detail::Approx(0.85));
  CHECK(series.count("mu_t"));
  CHECK(series.count("sigma_t"));
  CHECK(b.html.find("lift / sac + sig (adaptive, w/o AVM): L_ssg") != std::string::npos);
  CHECK(test::table_rows(b.html, "avm_ablation").at(0).at(5) == "without");
}

TEST_CASE("report: an experiment filter, several experiments, and databases with little in them", "[report]") {
  test::TempDir dir("report");
  const auto path = grid_db(dir);
  {
    auto db = db::Database::open(path);
    test::write_run(db, {.experiment = "other", .seed = 1, .success = {0.5}});
  }
  const auto all = build(path);
  CHECK(all.html.find("other: sac") != std::string::npos);  // labels name the experiment
  report::Options only;
  only.experiment = "other";
  const auto one = build(path, only);
  CHECK(one.data.runs.size() == 1);
  CHECK(test::table_rows(one.html, "runs").size() == 1);
  CHECK(one.html.find("No run in this report logged L_ssg") != std::string::npos);
  CHECK(one.html.find("so table 2 is empty") != std::string::npos);

  const std::string empty = dir.file("empty.db");
  db::Database::open(empty);
  const auto e = build(empty);
  CHECK(e.html.find("No finished run has evaluation episodes") != std::string::npos);
  CHECK(e.html.find("No finished run has an evaluation round") != std::string::npos);
  CHECK(test::table_rows(e.html, "runs") == Rows{{"no rows"}});
}
