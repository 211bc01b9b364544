// The generator ABI 1.3 end to end: a generator built against 1.1 still loads and runs with the
// host's defaults; a 1.3 generator's updates_per_step and imagined_capacity take effect, and
// survive a stop and resume (the same tables as the run left alone); host.env_steps matches the
// trainer's env steps, after the switch to reduced interaction and after the resume.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "run_tables.hpp"
#include "sqlite_rows.hpp"

using namespace siglab::test;

namespace {

const std::string kFixtures = std::string(SIGLAB_TEST_FIXTURE_DIR) + "/abi13";

std::string config(const std::string& generator, const std::string& trainer_extra = "") {
  return R"({"experiment": "abi13", "seed": 5, "env": {"name": "pendulum"}, "algorithm": {"name": "counting"},
    "generator": )" + generator + R"(,
    "trainer": {"total_timesteps": 600, "random_steps": 0, "eval_every": 0, "eval_episodes": 1, "log_every": 100,
                "imagined_capacity": 500)" + trainer_extra + "}}";
}

Result run_in(const TempDir& d, const std::string& json, const std::string& db) {
  return run_siglab({"run", write_config(d, json), "--db", db, "--plugin-dir", kFixtures, "--quiet"});
}

// The distinct period means of a scalar key, as text.
Rows values_of(const std::string& db, const std::string& key) {
  return query(db, "SELECT DISTINCT value FROM scalars WHERE key = '" + key + "' ORDER BY value");
}

}  // namespace

TEST_CASE("a generator built against ABI 1.1 loads and runs: one update per timestep, the configured imagined capacity",
          "[e2e][abi]") {
  TempDir d("abi-v11");
  const std::string db = d.file("v11.db");
  const Result r = run_in(d, config(R"({"name": "gen-v11"})"), db);
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  CHECK(query_one(db, "SELECT json_extract(plugins, '$[2].version') FROM runs") == "1.1.0");
  CHECK(values_of(db, "fixture/updates_in_timestep") == Rows{{"1.0"}});
  CHECK(values_of(db, "generator/updates_per_step") == Rows{{"1.0"}});
  CHECK(values_of(db, "buffer/imagined_capacity") == Rows{{"500.0"}});
  // One imagined transition per timestep from t = 8 (the first batch) on: the buffer fills to 500.
  CHECK(query_one(db, "SELECT value FROM scalars WHERE key = 'buffer/imagined' AND timestep = 600") == "500.0");
  CHECK(query_one(db, "SELECT value FROM scalars WHERE key = 'buffer/imagined' AND timestep = 300") == "293.0");
}

TEST_CASE("a C generator that passes the sink's refusal on without a message still fails naming the sink's reason",
          "[e2e][abi][sink]") {
  TempDir d("abi-v11-nan");
  const std::string db = d.file("nan.db");
  const Result r = run_in(d, config(R"({"name": "gen-v11", "config": {"nan_at": 50}})"), db);
  INFO(r.out);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains("generator 'gen-v11': imagine: failed (status -6); the host's sink refused it: "
                                    "imagined transition 0 of 1 has a non-finite reward"));
  CHECK(query_one(db, "SELECT timestep FROM events WHERE kind = 'nan_abort'") == "50");
}

TEST_CASE("advice.updates_per_step N runs N policy updates per timestep, and more than the host's maximum is refused",
          "[e2e][abi]") {
  TempDir d("abi-updates");
  const std::string db = d.file("five.db");
  const Result r = run_in(d, config(R"({"name": "probe13", "config": {"updates_per_step": 5}})"), db);
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  CHECK(values_of(db, "fixture/updates_in_timestep") == Rows{{"5.0"}});
  CHECK(values_of(db, "generator/updates_per_step") == Rows{{"5.0"}});
  // 0 is the host's default, 1.
  const std::string db0 = d.file("default.db");
  REQUIRE(run_in(d, config(R"({"name": "probe13"})"), db0).exit_code == 0);
  CHECK(values_of(db0, "fixture/updates_in_timestep") == Rows{{"1.0"}});

  const std::string bad = d.file("bad.db");
  const Result refused = run_in(d, config(R"({"name": "probe13", "config": {"updates_per_step": 1001}})"), bad);
  CHECK(refused.exit_code == 1);
  CHECK_THAT(refused.out, Catch::Contains("generator 'probe13': advice.updates_per_step is 1001, more than the host runs "
                                          "(at most 1000)"));
  const Result huge = run_in(d, config(R"({"name": "probe13", "config": {"capacity": 2000000000}})"), d.file("huge.db"));
  CHECK(huge.exit_code == 1);
  CHECK_THAT(huge.out, Catch::Contains("generator 'probe13': advice.imagined_capacity is 2000000000, more than the host "
                                       "keeps (at most 1000000000)"));
}

TEST_CASE("advice.imagined_capacity shrinks and grows the imagined buffer keeping the newest transitions across a "
          "resume, and host.env_steps is the trainer's, reduced interaction and resume included",
          "[e2e][abi][resume]") {
  // Capacity 40 (of the configured 500) from the start, 120 from t = 400; two imagined steps per
  // timestep. Fixed switch at 300 to one env step in four; a probe event every 50 timesteps.
  const std::string generator = R"({"name": "probe13", "config": {"capacity": 40, "grow_at": 400, "capacity_after": 120,
      "traj": 2, "probe_every": 50)";
  const std::string trainer = R"(, "total_timesteps": 700, "log_every": 50, "checkpoint_every": 100,
      "schedule": {"mode": "fixed", "switch_at": 300, "f_less": 0.25})";
  TempDir d("abi-capacity");
  const std::string reference = d.file("reference.db");
  const Result left_alone = run_in(d, config(generator + "}}", trainer), reference);
  INFO(left_alone.out);
  REQUIRE(left_alone.exit_code == 0);
  // Stopped at t = 250 (a SIGTERM the generator raises: capacity 40 then, not the config's 500)
  // and resumed from its checkpoint.
  const std::string db = d.file("resumed.db");
  const std::string stopped_config = write_config(d, config(generator + R"(, "stop_at": 250}})", trainer), "stopped.json");
  const Result stopped = run_siglab({"run", stopped_config, "--db", db, "--plugin-dir", kFixtures, "--quiet"});
  INFO(stopped.out);
  REQUIRE(stopped.exit_code == 130);
  CHECK(query_one(db, "SELECT failure_reason FROM runs") == "interrupted by SIGTERM at timestep 250");
  const Result resumed = run_siglab({"run", "--resume", "1", "--db", db, "--plugin-dir", kFixtures, "--quiet"});
  INFO(resumed.out);
  REQUIRE(resumed.exit_code == 0);
  require_same_tables(reference, db);

  for (const std::string& run : {reference, db}) {
    INFO(run);
    auto at = [&](const std::string& key, int t) {
      return query_one(run, "SELECT value FROM scalars WHERE key = '" + key + "' AND timestep = " + std::to_string(t));
    };
    CHECK(at("buffer/imagined_capacity", 350) == "40.0");
    CHECK(at("buffer/imagined", 350) == "40.0");
    CHECK(at("buffer/imagined", 400) == "42.0");  // grown at 400 keeping all 40, plus that timestep's 2
    CHECK(at("buffer/imagined_capacity", 700) == "120.0");
    CHECK(at("buffer/imagined", 700) == "120.0");
    // Only the newest are kept: with 40, every imagined row a batch draws is at most 19 timesteps
    // old; with 120 rows older than that come back into the batches.
    CHECK(query_one(run, "SELECT max(value) <= 19 FROM scalars WHERE key = 'fixture/imagined_max_age' "
                         "AND timestep BETWEEN 100 AND 350") == "1");
    CHECK(query_one(run, "SELECT max(value) > 30 FROM scalars WHERE key = 'fixture/imagined_max_age' "
                         "AND timestep > 600") == "1");
    // Every probe saw the env steps the trainer records at that timestep: 300 at the switch, then
    // one in four (350: 312, 700: 400).
    CHECK(query_one(run, "SELECT count(*) FROM events WHERE kind = 'probe'") == "14");
    CHECK(query_one(run, "SELECT count(*) FROM events WHERE kind = 'probe' "
                         "AND json_extract(payload, '$.env_steps') = env_steps "
                         "AND json_extract(payload, '$.t') = timestep") == "14");
    CHECK(query(run, "SELECT timestep, json_extract(payload, '$.env_steps') FROM events WHERE kind = 'probe' "
                     "AND timestep IN (300, 350, 700) ORDER BY timestep") ==
          Rows{{"300", "300"}, {"350", "312"}, {"700", "400"}});
  }
}
