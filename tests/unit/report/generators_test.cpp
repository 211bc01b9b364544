// The report's head-to-head section: success against env steps and against cumulative timed
// seconds, per group, only on tasks whose runs used more than one generator.
#include <catch2/catch.hpp>

#include "process.hpp"
#include "synthetic_db.hpp"

#include <siglab/report/report.hpp>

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
  // Two figures, one per axis, named after the task.
  int figures = 0;
  for (const auto& f : r.figures) figures += f.id == "h2h-steps-nav" || f.id == "h2h-seconds-nav";
  CHECK(figures == 2);
}
