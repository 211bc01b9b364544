// The report's per-cell table (success IQM with its interval, kappa, T_sig, delta, the paper and a
// verdict), its per-run table with the platform each run ran on, the paper file's checks and the
// Markdown output, on synthetic databases with hand-worked numbers.
#include <catch2/catch.hpp>

#include "process.hpp"
#include "synthetic_db.hpp"

#include <siglab/report/report.hpp>
#include <siglab/report/stats.hpp>

using namespace siglab;

namespace {

report::Report build(const std::string& path, const report::Options& o = {}) {
  auto db = db::Database::open(path, db::OpenMode::ReadOnly);
  return report::build_report(report::load(db, o.experiment), o);
}

const report::Table& table(const report::Report& r, const std::string& id) {
  for (const auto& t : r.tables)
    if (t.id == id) return t;
  FAIL("no table " << id);
  throw;
}

size_t column(const report::Table& t, const std::string& name) {
  for (size_t i = 0; i < t.columns.size(); ++i)
    if (t.columns[i] == name) return i;
  FAIL("no column " << name << " in " << t.id);
  throw;
}

// The row of `group` on `task`, as the HTML shows it (rounded), by column name.
std::map<std::string, std::string> row(const report::Table& t, const std::string& group, const std::string& task) {
  for (const auto& r : t.rows)
    if (r[column(t, "group")].html_text() == group && r[column(t, "task")].html_text() == task) {
      std::map<std::string, std::string> m;
      for (size_t i = 0; i < t.columns.size(); ++i) m[t.columns[i]] = r[i].html_text();
      return m;
    }
  FAIL("no row " << group << " / " << task);
  throw;
}

report::PaperTable paper_of(const std::string& text) {
  return report::parse_paper_table(nlohmann::json::parse(text), "p.json");
}

}  // namespace

TEST_CASE("cells: success IQM, kappa, T_sig and delta per treatment and task, worked by hand", "[report][cells]") {
  test::TempDir dir("cells_grid");
  const std::string path = dir.file("grid.db");
  {
    auto db = db::Database::open(path);
    test::write_grid(db);
  }
  const auto r = build(path);
  const auto& t = table(r, "cells");
  // Baseline lift: seeds 1 and 2 finished and reached 0.8 (the stale seed 3 does not count).
  auto base = row(t, "sac", "lift");
  CHECK(base["runs"] == "2");
  CHECK(base["reached"] == "2");
  CHECK(base["kappa"] == "500");
  CHECK(base["final success IQM"] == "1.00");
  CHECK(base["delta"] == "N/A");
  // SIG adaptive with AVM: final env steps 300 and 250, switches at 200 and 300; the failed seed 3
  // is left out. delta = (500 - 275) / 500.
  auto sig = row(t, "sac + sig (adaptive)", "lift");
  CHECK(sig["runs"] == "2");
  CHECK(sig["kappa"] == "275");
  CHECK(sig["T_sig"] == "250");
  CHECK(sig["switched"] == "2/2");
  CHECK(sig["delta"] == "45.00%");
  // Without AVM and with the fixed switch: groups of their own against the same baseline.
  CHECK(row(t, "sac + sig (adaptive, w/o AVM)", "lift")["delta"] == "30.00%");
  CHECK(row(t, "sac + sig (fixed)", "lift")["delta"] == "20.00%");
  // Door: the baseline never reaches 0.5, so delta is N/A although SIG reaches it.
  CHECK(row(t, "sac", "door")["reached"] == "0");
  CHECK(row(t, "sac + sig (adaptive)", "door")["reached"] == "1");
  CHECK(row(t, "sac + sig (adaptive)", "door")["delta"] == "N/A");
  // Final success of the door baseline, 0.25 in its last round, with an interval of one point.
  CHECK(row(t, "sac", "door")["final success IQM"] == "0.25");
  CHECK(row(t, "sac", "door")["CI low"] == "0.25");
}

TEST_CASE("cells: the IQM interval is the stratified bootstrap of the seeds' final success", "[report][cells]") {
  test::TempDir dir("cells_ci");
  const std::string path = dir.file("ci.db");
  {
    auto db = db::Database::open(path);
    for (int seed = 1; seed <= 5; ++seed)
      test::write_run(db, {.seed = seed, .success = {0, seed <= 2 ? 0.25 : 1.0}});
  }
  report::Options o;
  o.resamples = 500;
  o.seed = 7;
  const auto r = build(path, o);
  const auto& t = table(r, "cells");
  const auto expected = report::bootstrap_interval({{0.25, 0.25, 1, 1, 1}}, report::iqm, 500, 7);
  const auto& cells = t.rows.at(0);
  CHECK(cells[column(t, "final success IQM")].number == Approx(expected.point));
  CHECK(cells[column(t, "CI low")].number == Approx(expected.lo));
  CHECK(cells[column(t, "CI high")].number == Approx(expected.hi));
  CHECK(expected.lo < expected.hi);  // not a degenerate interval: the test can tell them apart
}

TEST_CASE("cells: SAC and SAC + MCAC, and SIG's RIM variants, are separate groups with their own baselines",
          "[report][cells]") {
  test::TempDir dir("cells_variants");
  const std::string path = dir.file("v.db");
  {
    auto db = db::Database::open(path);
    test::write_run(db, {.seed = 1, .mcac = 0, .success = {1}, .final_env_steps = 500});
    test::write_run(db, {.seed = 1, .mcac = 1, .success = {1}, .final_env_steps = 400});
    test::write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = 1, .avm = 1, .mcac = 1,
                         .rim = "levels", .success = {1}, .final_env_steps = 200, .switch_at = 100});
    test::write_run(db, {.generator = "sig", .switch_mode = "adaptive", .seed = 1, .avm = 1, .mcac = 1,
                         .rim = "l1", .success = {1}, .final_env_steps = 300, .switch_at = 100});
  }
  const auto r = build(path);
  const auto& t = table(r, "cells");
  CHECK(row(t, "sac", "lift")["kappa"] == "500");
  CHECK(row(t, "sac+mcac", "lift")["kappa"] == "400");
  // Against SM's 400, not SAC's 500 or the two mixed.
  CHECK(row(t, "sac+mcac + sig (adaptive)", "lift")["delta"] == "50.00%");
  CHECK(row(t, "sac+mcac + sig (adaptive, RIM l1)", "lift")["delta"] == "25.00%");
  CHECK(t.rows.size() == 4);
}

TEST_CASE("cells: with a paper table, the paper's kappa and delta and a verdict per full-SIG row",
          "[report][cells]") {
  test::TempDir dir("cells_paper");
  const std::string path = dir.file("grid.db");
  {
    auto db = db::Database::open(path);
    test::write_grid(db);
    // A task where SIG never switches and one where it costs success.
    test::write_run(db, {.env = "push", .seed = 1, .success = {1, 1}});
    test::write_run(db, {.env = "push", .generator = "sig", .switch_mode = "adaptive", .seed = 1, .avm = 1,
                         .success = {1, 1}});
    test::write_run(db, {.env = "navigation", .seed = 1, .success = {1, 1}});
    test::write_run(db, {.env = "navigation", .seed = 2, .success = {1, 1}});
    test::write_run(db, {.env = "navigation", .generator = "sig", .switch_mode = "adaptive", .seed = 1, .avm = 1,
                         .success = {1, 0.5}, .final_env_steps = 300, .switch_at = 100});
    test::write_run(db, {.env = "navigation", .generator = "sig", .switch_mode = "adaptive", .seed = 2, .avm = 1,
                         .success = {1, 0.75}, .final_env_steps = 300, .switch_at = 100});
  }
  report::Options o;
  o.paper = paper_of(R"({"source": "test", "rows": [{"label": "SAC", "algorithm": "sac", "mcac": false,
      "kappa0": {"lift": 600, "door": 600}, "kappa1": {"lift": 300},
      "delta": {"lift": 0.5, "door": null, "push": 0.1, "navigation": 0.2}}]})");
  const auto r = build(path, o);
  const auto& t = table(r, "cells");
  auto base = row(t, "sac", "lift");
  CHECK(base["paper"] == "SAC");
  CHECK(base["paper kappa"] == "600");
  CHECK(base["verdict"].empty());
  auto sig = row(t, "sac + sig (adaptive)", "lift");
  CHECK(sig["paper"] == "SAC + SIG");
  CHECK(sig["paper kappa"] == "300");
  CHECK(sig["paper delta"] == "50.00%");
  CHECK(sig["verdict"] == "agrees: both reduce (45.00% vs paper 50.00%)");
  // Only the full SIG (adaptive, with AVM) is set beside the paper's SIG row.
  CHECK(row(t, "sac + sig (fixed)", "lift")["paper"].empty());
  CHECK(row(t, "sac + sig (adaptive, w/o AVM)", "lift")["verdict"].empty());
  CHECK_THAT(row(t, "sac + sig (adaptive)", "door")["verdict"],
             Catch::StartsWith("agrees: the baseline never reached the threshold (paper N/A)"));
  CHECK_THAT(row(t, "sac + sig (adaptive)", "push")["verdict"],
             Catch::StartsWith("disagrees: SIG never switched, no reduction (paper 10.00%)"));
  CHECK_THAT(row(t, "sac + sig (adaptive)", "navigation")["verdict"], Catch::StartsWith("disagrees: SIG costs final success"));
}

TEST_CASE("cells: a paper file is checked, naming the file and the key", "[report][cells]") {
  auto error = [](const std::string& text) {
    try {
      paper_of(text);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(error(R"({"rows": []})") == "p.json: source: missing");
  CHECK(error(R"({"source": "s", "rows": []})") == "p.json: rows: must be a non-empty array");
  CHECK(error(R"({"source": "s", "rows": [{"label": "A", "algorithm": "sac"}]})") == "p.json: rows[0].mcac: missing");
  CHECK(error(R"({"source": "s", "rows": [{"label": "A", "algorithm": "sac", "mcac": false,
                  "kappa0": {"lift": "200000"}}]})") == "p.json: rows[0].kappa0.lift: must be a number");
  CHECK(error(R"({"source": "s", "rows": [{"label": "A", "algorithm": "sac", "mcac": false,
                  "delta": {"lift": 3}}]})") == "p.json: rows[0].delta.lift: out of range [-1000000.000000, 1.000000]");
  CHECK_THAT(error(R"({"source": "s", "rows": [{"label": "A", "algorithm": "sac", "mcac": false},
                  {"label": "B", "algorithm": "sac", "mcac": false}]})"),
             Catch::Contains("rows[1].algorithm: a second row for sac"));
  const auto ok = paper_of(R"({"source": "s", "rows": [{"label": "SM", "algorithm": "sac", "mcac": true,
                               "delta": {"lift": null}}]})");
  REQUIRE(ok.find("sac", 1) != nullptr);
  CHECK(ok.find("sac", 0) == nullptr);
  CHECK(ok.find("sac", 1)->delta.at("lift") == std::nullopt);
}

TEST_CASE("cells: run_results names each run's CPU and build from its platform events", "[report][cells]") {
  test::TempDir dir("cells_platform");
  const std::string path = dir.file("p.db");
  {
    auto db = db::Database::open(path);
    const int64_t a = test::write_run(db, {.seed = 1, .success = {1}});
    test::write_run(db, {.seed = 2, .success = {1}});
    const std::string ev = "INSERT INTO events(run_id, timestep, env_steps, kind, payload) VALUES (" +
                           std::to_string(a) + ", ";
    db.exec(ev + "0, 0, 'platform', '{\"cpu\":\"CPU A\",\"compiler\":\"GNU 12.2.0\",\"build_type\":\"Release\","
                 "\"native\":true,\"march_native\":\"znver4\",\"flags\":\"-O3 -march=native\","
                 "\"git_revision\":\"abc123\"}')");
    // A resume on the same machine adds nothing; one elsewhere adds a part.
    db.exec(ev + "200, 200, 'platform', '{\"cpu\":\"CPU A\",\"compiler\":\"GNU 12.2.0\",\"build_type\":\"Release\","
                 "\"native\":true,\"march_native\":\"znver4\",\"flags\":\"-O3 -march=native\","
                 "\"git_revision\":\"abc123\"}')");
    db.exec(ev + "300, 300, 'platform', '{\"cpu\":\"CPU B\",\"compiler\":\"GNU 12.2.0\",\"build_type\":\"Release\","
                 "\"native\":false,\"march_native\":\"\",\"flags\":\"-O3\",\"git_revision\":\"def456\"}')");
  }
  const auto r = build(path);
  const auto& t = table(r, "run_results");
  REQUIRE(t.rows.size() == 2);
  const auto& first = t.rows[0];
  CHECK(first[column(t, "cpu")].html_text() == "CPU A | CPU B");
  CHECK(first[column(t, "native")].html_text() == "1 | 0");
  CHECK(first[column(t, "flags")].html_text() == "-O3 -march=native | -O3");
  CHECK(first[column(t, "git_revision")].html_text() == "abc123 | def456");
  CHECK(first[column(t, "final success")].html_text() == "1.00");
  // A run from before the event: empty, not made up.
  CHECK(t.rows[1][column(t, "cpu")].html_text().empty());
}

TEST_CASE("markdown: a table with its title, caption, header and rows, with pipes in cells escaped", "[report][cells]") {
  report::Table t{"x", "A | title", "how", {"a", "b"}, {}};
  t.rows.push_back({report::Cell::str("x|y"), report::Cell::pct(0.5)});
  t.rows.push_back({report::Cell::missing(), report::Cell::num(1234.5, 1)});
  CHECK(report::markdown_table(t) ==
        "### A \\| title\n\nhow\n\n| a | b |\n|---|---|\n| x\\|y | 50.00% |\n| N/A | 1234.5 |\n\n");
  report::Report r;
  r.tables = {t, report::Table{"y", "Empty", "", {"c"}, {}}};
  CHECK(report::render_markdown(r, {"y"}) == "### Empty\n\n(no rows)\n\n");
}
