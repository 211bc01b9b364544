// A short SAC + SIG run on Navigation as a user runs it: the switch happens (small K and loose
// thresholds in this config), env steps after it grow at f_less, and the database reproduces
// kappa_1 = T_sig + (T - T_sig) f_less, also through experiments/sql/table2.sql.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "sqlite_rows.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

using namespace siglab::test;

namespace {

// Small networks keep it to seconds; f_less = 1/64 is exact in binary, so the host's step credit
// adds up without rounding and kappa_1 holds exactly.
const char* kSigRun = R"({
  "experiment": "e2e-sig", "seed": 5,
  "env": {"name": "navigation"},
  "algorithm": {"name": "sac", "config": {"hidden": [32, 32], "batch_size": 64, "tau": 0.05}},
  "generator": {"name": "sig", "config": {"hidden": [32, 32], "batch_size": 64, "eps": 3.0, "tau": 1.0,
                                           "k_consecutive": 300, "imagine_batch": 4}},
  "trainer": {"total_timesteps": 2000, "random_steps": 200, "eval_every": 1000, "eval_episodes": 2,
              "log_every": 250, "schedule": {"mode": "adaptive", "f_less": 0.015625}}
})";

}  // namespace

TEST_CASE("SAC + SIG on Navigation switches, then interacts at f_less, and the database gives kappa_1", "[e2e][sig]") {
  TempDir dir("sig_run");
  const std::string db = dir.file("sig.db");
  const Result r = run_siglab({"run", write_config(dir, kSigRun), "--db", db, "--quiet"});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  REQUIRE(query_one(db, "SELECT status FROM runs") == "finished");
  CHECK(query_one(db, "SELECT generator FROM runs") == "sig");

  // l0 at the first update, the switch with SII's numbers.
  CHECK(query_one(db, "SELECT count(*) FROM events WHERE kind = 'l0'") == "1");
  // SSG starts with the policy updates: at t = 64, when the buffer first holds a batch of 64.
  CHECK(query_one(db, "SELECT timestep FROM events WHERE kind = 'l0'") == "64");
  REQUIRE(query_one(db, "SELECT count(*) FROM events WHERE kind = 'switch'") == "1");
  const long t_sig = std::stol(query_one(db, "SELECT timestep FROM events WHERE kind = 'switch'"));
  CHECK(t_sig >= 300);  // K = 300 qualifying timesteps at least
  CHECK(t_sig < 2000);
  CHECK(query_one(db, "SELECT env_steps FROM events WHERE kind = 'switch'") == std::to_string(t_sig));
  const auto payload = nlohmann::json::parse(query_one(db, "SELECT payload FROM events WHERE kind = 'switch'"));
  CHECK(payload["mode"] == "adaptive");
  CHECK(payload["loss_mean"].get<double>() < 3.0);
  CHECK(payload["loss_std"].get<double>() < 1.0);

  // After the switch env_steps grows by f_less per timestep: exactly floor((t - T_sig) / 64).
  const Rows points = query(db, "SELECT timestep, env_steps FROM scalars WHERE key = 'sig/l_ssg' ORDER BY timestep");
  REQUIRE(points.size() == 8);
  for (const auto& p : points) {
    const long t = std::stol(p[0]), steps = std::stol(p[1]);
    INFO("timestep " << t);
    if (t <= t_sig) CHECK(steps == t);
    else CHECK(steps == t_sig + (t - t_sig) / 64);
  }
  const long kappa = std::stol(query_one(db, "SELECT env_steps FROM runs"));
  CHECK(kappa == t_sig + (2000 - t_sig) / 64);

  // The SII and imagination scalars, and imagined data in the policy batches.
  for (const char* key : {"sig/l_s", "sig/l_a", "sig/l_r", "sig/l_ssg", "sig/mu", "sig/sigma", "sig/h_sig",
                          "sig/r_sig", "sig/imagined_transitions", "sig/rejected_uncertain", "buffer/imagined"})
    CHECK(query_one(db, std::string("SELECT count(*) FROM scalars WHERE key = '") + key + "'") == "8");
  CHECK(std::stod(query_one(db, "SELECT max(value) FROM scalars WHERE key = 'buffer/imagined'")) > 0);
  CHECK(std::stod(query_one(db, "SELECT max(value) FROM scalars WHERE key = 'batch/imagined_fraction'")) > 0);

  // experiments/sql/table2.sql computes the same kappa_1 from T_sig and the config's f_less.
  const Rows table2 = query(db, read_file(kSource + "/experiments/sql/table2.sql"),
                           read_file(kSource + "/experiments/sql/variants.sql"));
  REQUIRE(table2.size() == 1);
  // experiment, env, variant, succeeded, t_task, t_sig, no_switch, kappa_formula, env_steps, ...
  CHECK(table2[0][2] == "sac + sig");
  CHECK(table2[0][5] == std::to_string(t_sig));
  CHECK(table2[0][7] == std::to_string(std::lround(t_sig + (2000.0 - t_sig) * 0.015625)));
  CHECK(table2[0][8] == std::to_string(kappa));
}

TEST_CASE("SAC + SIG runs are reproducible: the same seed gives identical scalars, events and episodes", "[e2e][sig][determinism]") {
  TempDir dir("sig_determinism");
  const std::string config = write_config(dir, kSigRun);
  for (const char* db : {"a.db", "b.db"})
    REQUIRE(run_siglab({"run", config, "--db", dir.file(db), "--quiet", "--set", "trainer.total_timesteps=600"}).exit_code == 0);
  for (const char* sql : {"SELECT timestep, env_steps, key, value FROM scalars ORDER BY key, timestep",
                          "SELECT timestep, env_steps, kind, payload FROM events ORDER BY event_id",
                          "SELECT timestep, env_steps, kind, return, length, success FROM episodes ORDER BY episode_id"}) {
    INFO(sql);
    const Rows a = query(dir.file("a.db"), sql);
    CHECK(a.size() > 1);
    CHECK(a == query(dir.file("b.db"), sql));
  }
}
