// The switch-back guard end to end: a generator that withdraws its readiness takes the run back
// to full interaction and, ready again, switches again; the events record each, and the env
// steps (kappa) and the views follow the schedule exactly.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "sqlite_rows.hpp"

using namespace siglab::test;

namespace {

const std::string kFixtures = std::string(SIGLAB_TEST_FIXTURE_DIR) + "/failing";

std::string config(const std::string& schedule_extra) {
  return R"({"experiment": "switch-back", "seed": 4, "env": {"name": "pendulum"},
    "algorithm": {"name": "failing", "config": {"fail_at": 1000000}},
    "generator": {"name": "toggle", "config": {"ready_from": 200, "ready_until": 400, "again_from": 600}},
    "trainer": {"total_timesteps": 1000, "random_steps": 1000, "eval_every": 0, "eval_episodes": 1, "log_every": 100,
                "schedule": {"mode": "adaptive", "f_less": 0.5)" + schedule_extra + "}}}";
}

}  // namespace

TEST_CASE("switch back: readiness withdrawn for K timesteps returns to full interaction, fresh readiness switches again",
          "[e2e][switch-back]") {
  TempDir d("switch-back");
  const std::string db = d.file("sb.db");
  const Result r = run_siglab({"run", write_config(d, config(R"(, "switch_back_after": 50)")), "--db", db, "--plugin-dir",
                               kFixtures, "--quiet"});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  CHECK(query(db, "SELECT kind, timestep FROM events WHERE kind IN ('switch', 'switch_back') ORDER BY event_id") ==
        Rows{{"switch", "200"}, {"switch_back", "449"}, {"switch", "600"}});
  CHECK_THAT(query_one(db, "SELECT json_extract(payload, '$.reason') FROM events WHERE kind = 'switch_back'"),
             Catch::Equals("switch_ready read 0 for 50 timesteps"));
  // t 1..200 interact (200), 201..449 at one in two (124), 450..600 again (151), 601..1000 at one
  // in two (200): 675 env steps.
  CHECK(query_one(db, "SELECT env_steps FROM runs") == "675");
  // T_sig is the first switch.
  CHECK(query(db, "SELECT switch_timestep, switch_env_steps, env_steps FROM v_env_steps") == Rows{{"200", "200", "675"}});
  CHECK(query(db, "SELECT timestep, value FROM scalars WHERE key = 'interaction/rate' AND timestep IN (300, 500, 700) "
                  "ORDER BY timestep") == Rows{{"300", "0.5"}, {"500", "1.0"}, {"700", "0.5"}});
}

TEST_CASE("switch back is off by default and leaves the config's key as it was", "[e2e][switch-back]") {
  TempDir d("switch-back-off");
  const std::string db = d.file("off.db");
  const Result r = run_siglab({"run", write_config(d, config("")), "--db", db, "--plugin-dir", kFixtures, "--quiet"});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  CHECK(query(db, "SELECT kind, timestep FROM events WHERE kind IN ('switch', 'switch_back')") == Rows{{"switch", "200"}});
  CHECK(query_one(db, "SELECT json_extract(config_json, '$.trainer.schedule.switch_back_after') IS NULL FROM runs") == "1");
  // 200 + floor(0.5 * 800) = 600.
  CHECK(query_one(db, "SELECT env_steps FROM runs") == "600");
}

TEST_CASE("the sink refuses a non-finite imagined transition and the failure names the generator", "[e2e][sink]") {
  TempDir d("sink-nan");
  const std::string db = d.file("sink.db");
  std::string c = config("");
  c.replace(c.find(R"("again_from": 600})"), std::string(R"("again_from": 600})").size(), R"("again_from": 600, "nan_at": 150})");
  const Result r = run_siglab({"run", write_config(d, c), "--db", db, "--plugin-dir", kFixtures, "--quiet"});
  INFO(r.out);
  CHECK(r.exit_code == 1);
  // The sink's reason reaches the generator's own exception through its last_error (ABI 1.3).
  CHECK_THAT(r.out, Catch::Contains("generator 'toggle': imagine: host callback failed: sink.append: imagined transition 0 "
                                    "of 1 has a non-finite next_obs"));
  CHECK(query_one(db, "SELECT status FROM runs") == "failed");
  CHECK(query_one(db, "SELECT MAX(value) FROM scalars WHERE key = 'buffer/imagined'") == "0.0");
  CHECK(query_one(db, "SELECT timestep FROM events WHERE kind = 'nan_abort'") == "150");
}
