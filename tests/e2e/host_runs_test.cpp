// siglab run writes a finished run whose rows read back with SQL; the same seed gives the same
// numbers, another seed other numbers.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "sqlite_rows.hpp"

#include <fstream>

using namespace siglab::test;

TEST_CASE("the quickstart config writes a finished run with scalars, eval episodes and its config", "[e2e]") {
  TempDir dir("quickstart");
  const std::string db = dir.file("q.db");
  const Result r = run_siglab({"run", kSource + "/experiments/quickstart.json", "--db", db});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("run 1 finished: 5000 timesteps, 5000 env steps"));
  CHECK_THAT(r.out, Catch::Contains("siglab query --db " + db));
  CHECK(query_one(db, "SELECT status FROM runs") == "finished");
  CHECK(query_one(db, "SELECT env_steps FROM runs") == "5000");
  CHECK(query_one(db, "SELECT count(*) FROM episodes WHERE kind = 'eval'") == "25");  // 5 rounds x 5
  CHECK(query_one(db, "SELECT count(DISTINCT timestep) FROM scalars") == "5");
  CHECK(query_one(db, "SELECT value FROM scalars WHERE key = 'buffer/real' AND timestep = 5000") == "5000.0");
  // The resolved config holds every default the run used.
  CHECK(query_one(db, "SELECT json_extract(config_json, '$.trainer.gamma') FROM runs") == "0.99");
  CHECK(query_one(db, "SELECT json_extract(config_json, '$.env.config.horizon') FROM runs") == "200");
  CHECK(query_one(db, "SELECT length(json_extract(plugins, '$[0].sha256')) FROM runs") == "64");
  CHECK(query_one(db, "SELECT experiment_id IS NOT NULL FROM runs") == "1");
  // Pendulum episodes are 200 steps; a random policy's return is far below zero.
  CHECK(query_one(db, "SELECT min(length) = 200 AND max(length) = 200 FROM episodes") == "1");
  CHECK(std::stod(query_one(db, "SELECT avg(return) FROM episodes WHERE kind = 'train'")) < -500);
}

TEST_CASE("the same seed gives identical scalars and episodes, another seed does not", "[e2e][determinism]") {
  TempDir dir("determinism");
  const std::string config = write_config(dir, kShortRun);
  for (const char* db : {"a.db", "b.db"}) REQUIRE(run_siglab({"run", config, "--db", dir.file(db), "--quiet"}).exit_code == 0);
  REQUIRE(run_siglab({"run", config, "--db", dir.file("c.db"), "--quiet", "--seed", "4"}).exit_code == 0);
  const std::string scalars = "SELECT timestep, env_steps, key, value FROM scalars ORDER BY key, timestep";
  const std::string episodes = "SELECT timestep, env_steps, kind, return, length, success FROM episodes ORDER BY rowid";
  const auto a_s = query(dir.file("a.db"), scalars), b_s = query(dir.file("b.db"), scalars);
  REQUIRE(a_s.size() > 10);
  CHECK(a_s == b_s);
  const auto a_e = query(dir.file("a.db"), episodes);
  CHECK(a_e == query(dir.file("b.db"), episodes));
  CHECK(a_e != query(dir.file("c.db"), episodes));
}

TEST_CASE("a run records the CPU model and the build's flags it ran with, for reproducing it", "[e2e]") {
  TempDir dir("platform");
  const std::string db = dir.file("p.db");
  REQUIRE(run_siglab({"run", write_config(dir, kShortRun), "--db", db, "--quiet"}).exit_code == 0);
  REQUIRE(query_one(db, "SELECT count(*) FROM events WHERE kind = 'platform' AND timestep = 0") == "1");
  auto field = [&](const std::string& key) {
    return query_one(db, "SELECT json_extract(payload, '$." + key + "') FROM events WHERE kind = 'platform'");
  };
  // The model name as /proc/cpuinfo gives it, read here independently.
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model;
  while (model.empty() && std::getline(cpuinfo, line))
    if (line.rfind("model name", 0) == 0) model = line.substr(line.find_first_not_of(" \t", line.find(':') + 1));
  if (!model.empty()) CHECK(field("cpu").rfind(model + " (", 0) == 0);
  CHECK_THAT(field("cpu"), Catch::Contains(" family ") && Catch::Contains(" model ") && Catch::Contains(" stepping "));
  CHECK_THAT(field("flags"), Catch::Contains("-Wall -Wextra"));
  CHECK(!field("compiler").empty());
  CHECK(field("git_revision") == query_one(db, "SELECT git_revision FROM runs"));
  CHECK(field("host") == query_one(db, "SELECT host FROM runs"));
  // native says whether the flags hold -march=native, and only then is the resolved arch named.
  const bool native = field("native") == "1";
  CHECK(native == (field("flags").find("-march=native") != std::string::npos));
  if (!native) CHECK(field("march_native").empty());
  // isa names the vector extensions compiled in; a portable build has x86-64's baseline only.
  CHECK_THAT(field("isa"), Catch::EndsWith("sse2"));
  if (!native) CHECK(field("isa") == "sse2");
}

TEST_CASE("overrides with --set are applied and recorded in the stored config", "[e2e]") {
  TempDir dir("override");
  const std::string db = dir.file("o.db");
  const Result r = run_siglab({"run", write_config(dir, kShortRun), "--db", db, "--quiet", "--set",
                           "trainer.total_timesteps=1200", "--set", "env.config.g=9.81"});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  CHECK(query_one(db, "SELECT env_steps FROM runs") == "1200");
  CHECK(query_one(db, "SELECT json_extract(config_json, '$.env.config.g') FROM runs") == "9.81");
  CHECK(query_one(db, "SELECT total_timesteps FROM runs") == "1200");
}

TEST_CASE("two runs in one database get their own rows", "[e2e]") {
  TempDir dir("two");
  const std::string db = dir.file("t.db");
  const std::string config = write_config(dir, kShortRun);
  REQUIRE(run_siglab({"run", config, "--db", db, "--quiet"}).exit_code == 0);
  REQUIRE(run_siglab({"run", config, "--db", db, "--quiet", "--seed", "9"}).exit_code == 0);
  CHECK(query_one(db, "SELECT count(*) FROM runs WHERE status = 'finished'") == "2");
  CHECK(query_one(db, "SELECT group_concat(seed) FROM (SELECT seed FROM runs ORDER BY run_id)") == "3,9");
  CHECK(query_one(db, "SELECT count(DISTINCT run_id) FROM scalars") == "2");
}

TEST_CASE("without trainer.demo_episodes a run takes the task's demo count and records it", "[e2e][demos]") {
  TempDir dir("task-demos");
  const std::string db = dir.file("d.db");
  const std::string config = write_config(dir, R"({
    "experiment": "e2e", "seed": 1, "env": {"name": "extraction"},
    "algorithm": {"name": "sac", "config": {"mcac": true, "hidden": [16, 16], "batch_size": 16}},
    "trainer": {"total_timesteps": 60, "eval_every": 0, "eval_episodes": 1, "log_every": 30, "replay_capacity": 10000}
  })");
  const Result r = run_siglab({"run", config, "--db", db, "--quiet"});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  CHECK(query_one(db, "SELECT json_extract(config_json, '$.trainer.demo_episodes') FROM runs") == "50");
  CHECK(query_one(db, "SELECT count(*) FROM episodes WHERE kind = 'demo'") == "50");
  // A task that declares none (Pendulum) records the host's default; an explicit count wins.
  REQUIRE(run_siglab({"run", write_config(dir, kShortRun, "p.json"), "--db", dir.file("p.db"), "--quiet"}).exit_code == 0);
  CHECK(query_one(dir.file("p.db"), "SELECT json_extract(config_json, '$.trainer.demo_episodes') FROM runs") == "20");
  REQUIRE(run_siglab({"run", config, "--db", dir.file("e.db"), "--quiet", "--set", "trainer.demo_episodes=3"}).exit_code == 0);
  CHECK(query_one(dir.file("e.db"), "SELECT count(*) FROM episodes WHERE kind = 'demo'") == "3");
}
