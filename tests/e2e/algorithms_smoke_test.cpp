// Each of the ten algorithms runs end to end on every task through the host, from the committed
// paper configs (experiments/paper/algorithms/) cut to a short budget and small networks: the run
// finishes, demonstrations are collected and pretrained on, evaluations and each algorithm's own
// losses reach the database.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "sqlite_rows.hpp"

#include <string>
#include <vector>

using namespace siglab::test;

namespace {

struct Algorithm {
  std::string label, plugin;
  bool mcac;
  std::string own_scalar;  // a scalar only this algorithm family reports
};

const std::vector<Algorithm> kAlgorithms = {
    {"sac", "sac", false, "alpha"},      {"td3", "td3", false, "loss/actor"}, {"gqe", "gqe", false, "alpha"},
    {"oefd", "oefd", false, "loss/bc"},  {"cql", "cql", false, "loss/cql"},   {"sm", "sac", true, "alpha"},
    {"tm", "td3", true, "loss/actor"},   {"gm", "gqe", true, "alpha"},        {"om", "oefd", true, "loss/bc"},
    {"cm", "cql", true, "loss/cql"}};

std::vector<std::string> short_run(const std::string& task, const std::string& label, const std::string& db) {
  return {"run", kSource + "/experiments/paper/algorithms/" + task + "-" + label + ".json", "--db", db, "--quiet",
          "--set", "trainer.total_timesteps=150", "--set", "trainer.eval_every=75", "--set", "trainer.eval_episodes=1",
          "--set", "trainer.log_every=50", "--set", "trainer.demo_episodes=3", "--set", "algorithm.config.hidden=[16,16]",
          "--set", "algorithm.config.batch_size=32", "--set", "algorithm.config.pretrain_updates=20",
          "--set", "trainer.replay_capacity=20000"};
}

void run_all_ten(const std::string& task) {
  TempDir dir("ten-" + task);
  const std::string db = dir.file("ten.db");
  for (const Algorithm& a : kAlgorithms) {
    INFO(a.label << " on " << task);
    const Result r = run_siglab(short_run(task, a.label, db));
    INFO(r.out);
    REQUIRE(r.exit_code == 0);
  }
  const auto runs = query(db, "SELECT run_id, status, json_extract(config_json, '$.algorithm.name'), "
                              "json_extract(config_json, '$.algorithm.config.mcac') FROM runs ORDER BY run_id");
  REQUIRE(runs.size() == kAlgorithms.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Algorithm& a = kAlgorithms[i];
    const std::string id = runs[i][0];
    INFO(a.label << " on " << task << " (run " << id << ")");
    CHECK(runs[i][1] == "finished");
    CHECK(runs[i][2] == a.plugin);
    CHECK(runs[i][3] == (a.mcac ? "1" : "0"));
    CHECK(query_one(db, "SELECT count(*) FROM episodes WHERE kind = 'demo' AND run_id = " + id) == "3");
    CHECK(query_one(db, "SELECT count(*) FROM episodes WHERE kind = 'eval' AND run_id = " + id) == "2");
    CHECK(query_one(db, "SELECT count(*) > 0 FROM scalars WHERE key = 'loss/critic' AND run_id = " + id) == "1");
    CHECK(query_one(db, "SELECT count(*) > 0 FROM scalars WHERE key = '" + a.own_scalar + "' AND run_id = " + id) == "1");
    CHECK(query_one(db, "SELECT count(*) FROM scalars WHERE key = 'loss/critic' AND NOT (value BETWEEN -1e30 AND 1e30) "
                        "AND run_id = " + id) == "0");
  }
}

}  // namespace

TEST_CASE("the ten algorithms run end to end on Navigation", "[e2e][algorithms]") { run_all_ten("navigation"); }
TEST_CASE("the ten algorithms run end to end on Extraction", "[e2e][algorithms]") { run_all_ten("extraction"); }
TEST_CASE("the ten algorithms run end to end on Push", "[e2e][algorithms]") { run_all_ten("push"); }
TEST_CASE("the ten algorithms run end to end on Lift", "[e2e][algorithms]") { run_all_ten("lift"); }
TEST_CASE("the ten algorithms run end to end on Door", "[e2e][algorithms]") { run_all_ten("door"); }

TEST_CASE("GQE and CQL runs are reproducible from the seed", "[e2e][algorithms][determinism]") {
  TempDir dir("ten-determinism");
  for (const char* label : {"gm", "cm"})
    for (const char* db : {"a.db", "b.db"}) REQUIRE(run_siglab(short_run("navigation", label, dir.file(db))).exit_code == 0);
  const std::string scalars = "SELECT run_id, timestep, key, value FROM scalars WHERE key NOT LIKE 'timing/%' ORDER BY run_id, key, timestep";
  const auto a = query(dir.file("a.db"), scalars);
  REQUIRE(a.size() > 20);
  CHECK(a == query(dir.file("b.db"), scalars));
}
