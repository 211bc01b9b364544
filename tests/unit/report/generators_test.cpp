// The report's head-to-head section: success against env steps and against cumulative timed
// seconds, per group, only on tasks whose runs used more than one generator.
#include <catch2/catch.hpp>

#include "process.hpp"
#include "synthetic_db.hpp"

#include <siglab/report/report.hpp>

#include <map>
#include <string>
#include <vector>

using namespace siglab;

namespace {

// Adds timings at t = 100..500 for a run: `per_period` seconds each period, split over two phases.
void add_timings(db::Database& db, int64_t run_id, double per_period) {
  db.exec("DELETE FROM timings WHERE run_id = " + std::to_string(run_id));
  for (int t = 100; t <= 500; t += 100)
    for (const char* phase : {"update", "generator_train"})
      db.exec("INSERT INTO timings(run_id, timestep, phase, seconds) VALUES (" + std::to_string(run_id) + ", " +
              std::to_string(t) + ", '" + phase + "', " + std::to_string(per_period / 2) + ")");
}

}  // namespace

TEST_CASE("generators section: success against env steps and cumulative timed seconds", "[report][generators]") {
  test::TempDir dir("h2h");
  const std::string path = dir.file("h2h.db");
  {
    auto db = db::Database::open(path);
    for (int seed : {1, 2}) {
      add_timings(db, test::write_run(db, {.env = "nav", .seed = seed, .success = {0, 0, 0.5, 0.5, 1}}), 1.0);
      add_timings(db, test::write_run(db, {.env = "nav", .generator = "mbpo", .seed = seed, .avm = 1,
                                           .success = {0.5, 1, 1, 1, 1}}), seed == 1 ? 10.0 : 20.0);
    }
    // Lift has one generator only: no head-to-head there.
    test::write_run(db, {.env = "lift", .seed = 1, .success = {0, 1}});
  }
  auto db = db::Database::open(path, db::OpenMode::ReadOnly);
  const auto r = report::build_report(report::load(db, std::nullopt), {});
  const report::Table* t = nullptr;
  for (const auto& x : r.tables)
    if (x.id == "generators") t = &x;
  REQUIRE(t != nullptr);
  // env, group, timestep, n, env_steps, seconds, success_mean, success_stderr
  std::map<std::pair<std::string, double>, std::vector<std::string>> rows;
  for (const auto& row : t->rows) {
    CHECK(row[0].html_text() == "nav");
    std::vector<std::string> cells;
    for (const auto& c : row) cells.push_back(c.csv_text());
    rows[{row[1].html_text(), std::stod(row[2].csv_text())}] = cells;
  }
  CHECK(rows.size() == 10);  // two groups x five evaluation timesteps
  const auto none = rows.at({"sac", 300.0}), mbpo = rows.at({"sac + mbpo (no switch)", 300.0});
  CHECK(none[3] == "2");
  CHECK(std::stod(none[4]) == 300);  // env steps
  CHECK(std::stod(none[5]) == Approx(3.0));  // 3 periods of 1 s
  CHECK(std::stod(mbpo[5]) == Approx(45.0));  // mean of 30 s and 60 s
  CHECK(std::stod(none[6]) == Approx(0.5));
  CHECK(std::stod(mbpo[6]) == Approx(1.0));
  // Runs that recorded the trainer's cpu timing are measured by it, not by their phases' wall sum.
  {
    auto rw = db::Database::open(path);
    rw.exec("INSERT INTO timings(run_id, timestep, phase, seconds) SELECT run_id, timestep, 'cpu', 0.5 FROM timings "
            "WHERE phase = 'update' AND run_id IN (SELECT run_id FROM runs WHERE generator = 'none' AND env = 'nav')");
  }
  {
    auto ro = db::Database::open(path, db::OpenMode::ReadOnly);
    const auto data = report::load(ro, std::nullopt);
    CHECK(data.cpu_timed.size() == 2);
    const auto with_cpu = report::build_report(data, {});
    for (const auto& x : with_cpu.tables)
      if (x.id == "generators")
        for (const auto& row : x.rows)
          if (row[1].html_text() == "sac" && row[2].csv_text() == "300") CHECK(std::stod(row[5].csv_text()) == Approx(1.5));
  }
  // --budget: evaluations up to that many env steps only.
  report::Options budget;
  budget.budget = 300;
  const auto cut = report::build_report(report::load(db, std::nullopt), budget);
  for (const auto& x : cut.tables)
    if (x.id == "generators") {
      CHECK(x.rows.size() == 6);
      for (const auto& row : x.rows) CHECK(std::stod(row[4].csv_text()) <= 300);
    }
  // The summary: each group at the end of its budget (the whole run here, then --budget 300).
  auto summary_of = [](const report::Report& rep) {
    std::map<std::string, std::vector<std::string>> rows;  // group -> cells as CSV text
    for (const auto& x : rep.tables)
      if (x.id == "generators_summary")
        for (const auto& row : x.rows) {
          std::vector<std::string> cells;
          for (const auto& c : row) cells.push_back(c.csv_text());
          rows[row[1].html_text()] = cells;
        }
    return rows;
  };
  // env, group, n, final success, stderr, last rounds, env steps, seconds, reached, steps to threshold, seconds to it
  const auto whole = summary_of(r);
  REQUIRE(whole.size() == 2);  // Lift's single group has no head-to-head
  const auto& sw = whole.at("sac");
  CHECK(std::stod(sw[3]) == Approx(1.0));
  CHECK(std::stod(sw[5]) == Approx(0.4));  // mean of 0, 0, 0.5, 0.5, 1
  CHECK(std::stod(sw[6]) == 500);
  CHECK(std::stod(sw[7]) == Approx(5.0));
  CHECK(sw[8] == "2");
  CHECK(std::stod(sw[9]) == 500);
  const auto& mw = whole.at("sac + mbpo (no switch)");
  CHECK(std::stod(mw[5]) == Approx(0.9));
  CHECK(std::stod(mw[9]) == 200);
  CHECK(std::stod(mw[10]) == Approx(30.0));  // 20 s and 40 s by t = 200
  const auto cut_rows = summary_of(cut);
  const auto& sc = cut_rows.at("sac");
  CHECK(std::stod(sc[3]) == Approx(0.5));
  CHECK(std::stod(sc[4]) == Approx(0.0));
  CHECK(std::stod(sc[5]) == Approx(0.5 / 3));
  CHECK(sc[8] == "0");
  CHECK(sc[9].empty());  // N/A: no run reached the threshold within the budget
  CHECK(std::stod(cut_rows.at("sac + mbpo (no switch)")[5]) == Approx(2.5 / 3));
  // Two figures, one per axis, named after the task.
  int figures = 0;
  for (const auto& f : r.figures) figures += f.id == "h2h-steps-nav" || f.id == "h2h-seconds-nav";
  CHECK(figures == 2);
}
