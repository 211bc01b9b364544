// siglab sweep expand and siglab run --manifest, as a user calls them.
#include <catch2/catch.hpp>

#include "sqlite_rows.hpp"
#include "sweep_support.hpp"

#include <filesystem>

using namespace siglab::test;

TEST_CASE("sweep expand: one line per cell, the same keys every time", "[e2e][sweep]") {
  TempDir dir("sweep-expand");
  const auto sweep = write_sweep(dir, {{"algorithm", {"random"}}, {"trainer.eval_episodes", {1, 2, 3}},
                                       {"seed", {1, 2, 3, 4}}});
  const auto first = run_siglab({"sweep", "expand", sweep, "--out", dir.file("a.jsonl")});
  REQUIRE(first.exit_code == 0);
  CHECK_THAT(first.out, Catch::Contains("12 cells"));
  REQUIRE(run_siglab({"sweep", "expand", sweep, "--out", dir.file("b.jsonl")}).exit_code == 0);
  const auto keys = manifest_keys(dir.file("a.jsonl"));
  CHECK(keys.size() == 12);
  CHECK(keys == manifest_keys(dir.file("b.jsonl")));
  CHECK(read_file(dir.file("a.jsonl")) == read_file(dir.file("b.jsonl")));
  // Without --out the manifest goes to standard output, line for line the same.
  const auto to_stdout = run_siglab({"sweep", "expand", sweep});
  CHECK(to_stdout.out == read_file(dir.file("a.jsonl")));
  // A refused sweep is a usage error naming the cell.
  const auto bad = write_sweep(dir, {{"generator", {"none"}}, {"switch", {"adaptive"}}}, 2000, "bad.json");
  const auto r = run_siglab({"sweep", "expand", bad});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("cell generator=none switch=adaptive"));
}

TEST_CASE("sweep expand --estimate: each cell's CPU time from a cost table, what the plugins declare", "[e2e][sweep]") {
  TempDir dir("sweep-estimate");
  const auto sweep =
      write_sweep(dir, nlohmann::json::parse(R"({"algorithm": ["random", {"name": "sac", "config": {"batch_size": 128}}]})"));
  write_file(dir.file("costs.json"), R"({"machine": "e2e table", "update_ms": {"sac": {"256x256": 10}},
                                         "batch": {"sac": 256}, "env_step_us": {"pendulum": 1000}})");
  const auto r = run_siglab({"sweep", "expand", sweep, "--estimate", "--costs", dir.file("costs.json"), "--out",
                             dir.file("m.jsonl")});
  REQUIRE(r.exit_code == 0);
  // sac: 2,000 updates at batch 128 (the config's, read by the plugin) of 5 ms; both cells: 2,000
  // training steps and 3 evaluations of 2 episodes of pendulum's 200 steps, at 1 ms a step.
  CHECK_THAT(r.out, Catch::Contains("cell 0: 3 CPU s"));
  CHECK_THAT(r.out, Catch::Contains("cell 1: 13 CPU s"));
  CHECK_THAT(r.out, Catch::Contains("estimated: 16 CPU s for 2 cells"));
  CHECK_THAT(r.out, Catch::Contains("costs: e2e table"));
  CHECK_THAT(r.out, !Catch::Contains("\"key\""));  // the manifest went to the file only
  CHECK(manifest_keys(dir.file("m.jsonl")).size() == 2);
  // A generator's advice counts: MBPO asks for 20 policy updates per timestep (2,000 x 20 x 10 ms,
  // plus the same env steps; the table prices no MBPO training here, and says so).
  const auto with_mbpo = write_sweep(
      dir, nlohmann::json::parse(R"({"algorithm": ["sac"], "generator": ["none", "mbpo"]})"), 2000, "mbpo.json");
  const auto m = run_siglab({"sweep", "expand", with_mbpo, "--estimate", "--costs", dir.file("costs.json")});
  REQUIRE(m.exit_code == 0);
  CHECK_THAT(m.out, Catch::Contains("cell 0: 23 CPU s"));
  CHECK_THAT(m.out, Catch::Contains("cell 1: 6.7 CPU min"));
  CHECK_THAT(m.out, Catch::Contains("note: no benchmarked cost for update of generator mbpo"));
  const auto missing = run_siglab({"sweep", "expand", sweep, "--estimate", "--costs", dir.file("none.json")});
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.out, Catch::Contains("none.json"));
}

TEST_CASE("run --manifest --index runs one cell and stores its key", "[e2e][sweep]") {
  TempDir dir("sweep-manifest");
  const auto sweep = write_sweep(dir, {{"seed", {7, 8}}});
  REQUIRE(run_siglab({"sweep", "expand", sweep, "--out", dir.file("m.jsonl")}).exit_code == 0);
  const auto keys = manifest_keys(dir.file("m.jsonl"));
  const auto r = run_siglab({"run", "--manifest", dir.file("m.jsonl"), "--index", "1", "--db", dir.file("c.db")});
  REQUIRE(r.exit_code == 0);
  CHECK(query(dir.file("c.db"), "SELECT seed, run_key, status FROM runs") ==
        Rows{{"8", keys[1], "finished"}});
  // The cell runs as expanded: overrides would change it under its key.
  CHECK(run_siglab({"run", "--manifest", dir.file("m.jsonl"), "--index", "0", "--seed", "3"}).exit_code == 2);
  const auto missing = run_siglab({"run", "--manifest", dir.file("m.jsonl"), "--index", "5", "--db", dir.file("x.db")});
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.out, Catch::Contains("no cell 5"));
  CHECK_FALSE(std::filesystem::exists(dir.file("x.db")));
}
