// siglab report as a user runs it: real runs of the built-in plugins, one HTML file checked by
// parsing it and by rendering it in headless chromium, and the CSV export.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "html_scan.hpp"
#include "sqlite_rows.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

using namespace siglab::test;

namespace {

// Five short runs: three seeds of random on pendulum, and two with a fixed switch at t = 1500
// ("Less Interact"), so that table 2 and the dotted after-switch curves have something to show.
std::string make_db(const TempDir& dir) {
  const std::string db = dir.file("real.db"), config = write_config(dir, kShortRun);
  for (const char* seed : {"1", "2", "3"})
    REQUIRE(run_siglab({"run", config, "--db", db, "--seed", seed, "--quiet"}).exit_code == 0);
  for (const char* seed : {"1", "2"})
    REQUIRE(run_siglab({"run", config, "--db", db, "--seed", seed, "--quiet", "--set", "trainer.schedule.mode=fixed",
                        "--set", "trainer.schedule.switch_at=1500", "--set", "trainer.schedule.f_less=0.1"})
                .exit_code == 0);
  return db;
}

// chromium (Debian) or chromium-browser, from PATH; empty when neither is installed.
std::string find_chromium() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    for (const char* name : {"chromium", "chromium-browser"})
      if (std::filesystem::exists(d + "/" + name)) return d + "/" + name;
  return {};
}

// Every polyline has at least two finite x,y pairs.
void check_polylines(const std::string& html) {
  const auto all = polyline_points(html);
  CHECK(all.size() >= 10);
  for (const auto& pts : all) {
    std::stringstream ss(pts);
    int pairs = 0;
    for (std::string pair; ss >> pair; ++pairs) {
      const auto comma = pair.find(',');
      REQUIRE(comma != std::string::npos);
      CHECK(std::isfinite(std::stod(pair.substr(0, comma))));
      CHECK(std::isfinite(std::stod(pair.substr(comma + 1))));
    }
    CHECK(pairs >= 2);
  }
}

}  // namespace

TEST_CASE("siglab report: one self-contained HTML page of real runs, rendered by headless chromium", "[e2e]") {
  TempDir dir("report-e2e");
  const std::string db = make_db(dir), html_path = dir.file("report.html");
  const Result r = run_siglab({"report", "--db", db, "--out", html_path, "--smooth", "0.5"});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("5 runs -> "));
  const std::string html = read_file(html_path);

  // Self-contained: no script, no external resource.
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("src=") == std::string::npos);
  CHECK(html.find("href=\"http") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);

  // 3 curve plots for pendulum, 2 performance profiles; each svg has content.
  CHECK(count(html, "<svg") == 5);
  CHECK(count(html, "<svg") == count(html, "</svg>"));
  for (size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) {
    const std::string svg = html.substr(at, html.find("</svg>", at) - at);
    CHECK(count(svg, "<text") >= 5);
    CHECK(count(svg, "<polyline") >= 1);
  }
  check_polylines(html);
  CHECK(count(html, "<polygon") >= 2);                         // the standard-error bands
  CHECK(count(html, "stroke-dasharray=\"1.5,3\"") >= 2);       // dotted after the fixed switch
  CHECK(html.find("random (fixed switch, less interact)") != std::string::npos);

  // The run list matches the runs table, the fixed runs with their switch at 1500.
  const auto runs = table_rows(html, "runs");
  REQUIRE(runs.size() == 5);
  for (const auto& row : runs) CHECK(row[8] == "finished");
  CHECK(runs[3][11] == "1500");
  CHECK(runs[3][9] == query_one(db, "SELECT env_steps FROM runs WHERE run_id = 4"));

  // --format csv: a file per table.
  const Result c = run_siglab({"report", "--db", db, "--format", "csv", "--out", dir.file("csv")});
  INFO(c.out);
  CHECK(c.exit_code == 0);
  for (const char* f : {"runs", "curves", "table2", "reduction_ratio", "switch_ablation", "avm_ablation",
                        "iqm_success", "iqm_return", "config_diff", "timings", "losses"})
    CHECK(std::filesystem::exists(dir.file(std::string("csv/") + f + ".csv")));
  CHECK(count(read_file(dir.file("csv/runs.csv")), "\n") == 6);

  const std::string chromium = find_chromium();
  if (chromium.empty()) {
    WARN("chromium is not installed (scripts/install-deps.sh installs it): the screenshot check is skipped");
    return;
  }
  const std::string png = dir.file("report.png");
  // timeout(1): a browser that hangs fails this test instead of stalling the suite.
  const Result shot = run({"timeout", "120", chromium, "--headless", "--disable-gpu", "--no-sandbox", "--hide-scrollbars",
                           "--user-data-dir=" + dir.file("chromium-profile"), "--screenshot=" + png,
                           "--window-size=1280,2000", "file://" + html_path});
  INFO(shot.out);
  REQUIRE(std::filesystem::exists(png));
  const std::string image = read_file(png);
  CHECK(image.substr(1, 3) == "PNG");
  CHECK(image.size() > 40000);  // a blank 1280x2000 page compresses to a few kB
}

TEST_CASE("siglab report refuses a missing database and an unknown experiment", "[e2e]") {
  TempDir dir("report-bad");
  Result r = run_siglab({"report", "--help"});
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("--smooth"));
  r = run_siglab({"report", "--db", dir.file("missing.db"), "--out", dir.file("x.html")});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("missing.db: no such database file"));
  const std::string db = dir.file("one.db");
  REQUIRE(run_siglab({"run", write_config(dir, kShortRun), "--db", db, "--quiet"}).exit_code == 0);
  r = run_siglab({"report", "--db", db, "--experiment", "nope", "--out", dir.file("x.html")});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("no runs in experiment 'nope'"));
  CHECK(!std::filesystem::exists(dir.file("x.html")));
  r = run_siglab({"report", "--db", db, "--smooth", "1.5"});
  CHECK(r.exit_code == 2);
}

TEST_CASE("siglab report --format md --paper --figures: Markdown tables with the paper's numbers, SVG files",
          "[e2e]") {
  TempDir dir("report-md");
  const std::string db = dir.file("one.db");
  REQUIRE(run_siglab({"run", write_config(dir, kShortRun), "--db", db, "--quiet"}).exit_code == 0);
  const std::string paper = kSource + "/experiments/paper/table2.paper.json";
  Result r = run_siglab({"report", "--db", db, "--format", "md", "--paper", paper, "--tables", "cells", "run_results",
                         "--figures", dir.file("figs"), "--out", dir.file("t.md")});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  const std::string md = read_file(dir.file("t.md"));
  CHECK_THAT(md, Catch::StartsWith("### Every treatment and task"));
  CHECK_THAT(md, Catch::Contains("| group | task | runs | reached |"));
  CHECK_THAT(md, Catch::Contains("SIG paper's table 2"));  // the paper file's source, in the caption
  CHECK_THAT(md, Catch::Contains("### Every run: its cell, result, and the CPU and build it ran on"));
  CHECK(count(md, "### ") == 2);  // only the two tables asked for
  // The run's own platform event, in its row.
  const std::string cpu = query_one(db, "SELECT json_extract(payload, '$.cpu') FROM events WHERE kind = 'platform'");
  CHECK_THAT(md, Catch::Contains(cpu));
  CHECK(std::filesystem::exists(dir.file("figs/success-pendulum.svg")));
  CHECK_THAT(read_file(dir.file("figs/success-pendulum.svg")), Catch::StartsWith("<svg"));

  // A paper file with a mistake is named with its key; an unknown table id is named.
  write_file(dir.file("bad.json"), R"({"source": "x", "rows": [{"label": "A", "algorithm": "sac", "mcac": "no"}]})");
  r = run_siglab({"report", "--db", db, "--format", "md", "--paper", dir.file("bad.json"), "--out", dir.file("b.md")});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("bad.json: rows[0].mcac: must be true or false"));
  r = run_siglab({"report", "--db", db, "--format", "md", "--tables", "nope", "--out", dir.file("c.md")});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("--tables: no table 'nope'"));
  CHECK(!std::filesystem::exists(dir.file("c.md")));
}
