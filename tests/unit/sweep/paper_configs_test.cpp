// experiments/paper/algorithms/ holds the seed-1 cells of algorithms.sweep.json: the files and the
// sweep (with paper.rules.json) must agree, and they carry the spec's per-task values.
#include <catch2/catch.hpp>

#include "run/run_config.hpp"
#include "sweep/sweep_file.hpp"

#include <map>
#include <string>

using namespace siglab;

namespace {
const std::string kPaper = std::string(SIGLAB_TEST_SOURCE_DIR) + "/experiments/paper/";
const std::map<std::string, std::string> kMcacLabel = {
    {"sac", "sm"}, {"td3", "tm"}, {"gqe", "gm"}, {"oefd", "om"}, {"cql", "cm"}};
}  // namespace

TEST_CASE("the ten algorithms' paper configs are the sweep's seed-1 cells", "[sweep][paper]") {
  const auto cells = sweep::expand_file(kPaper + "algorithms.sweep.json");
  int files = 0;
  for (const auto& cell : cells) {
    if (cell.axes.at("seed") != 1) continue;
    const std::string algorithm = cell.axes.at("algorithm");
    const std::string label = cell.axes.at("algorithm.config.mcac").get<bool>() ? kMcacLabel.at(algorithm) : algorithm;
    const std::string path = kPaper + "algorithms/" + cell.axes.at("task").get<std::string>() + "-" + label + ".json";
    INFO(path << " (rewrite with experiments/tools/write_algorithm_configs.py)");
    CHECK(run::load_json_file(path) == cell.config);
    ++files;
  }
  CHECK(files == 50);
}

TEST_CASE("the paper configs carry the spec's per-task values", "[sweep][paper]") {
  auto config = [](const std::string& name) { return run::load_json_file(kPaper + "algorithms/" + name + ".json"); };
  auto algo = [&](const std::string& name, const char* key) { return config(name).at("algorithm").at("config").value(key, nlohmann::json()); };
  // GQE's n / lambda per task.
  CHECK(algo("navigation-gqe", "n") == 32);
  CHECK(algo("extraction-gm", "n") == 8);
  CHECK(algo("extraction-gm", "lambda") == 0.95);
  CHECK(algo("push-gqe", "lambda") == 0.95);
  CHECK(algo("door-gqe", "n") == 16);
  // Pretraining: 2,000 on Navigation for SAC, TD3, OEFD; none for GQE; CQL keeps its 10,000.
  CHECK(algo("navigation-sm", "pretrain_updates") == 2000);
  CHECK(algo("navigation-om", "pretrain_updates") == 2000);
  CHECK(algo("navigation-gqe", "pretrain_updates").is_null());
  CHECK(algo("navigation-cql", "pretrain_updates").is_null());
  CHECK(algo("lift-sac", "pretrain_updates").is_null());
  // Fixed alpha per task for SAC (and GQE); tau 0.05 on Navigation only.
  CHECK(algo("lift-sac", "alpha") == 0.05);
  CHECK(algo("push-sm", "alpha") == 0.1);
  CHECK(algo("navigation-td3", "tau") == 0.05);
  CHECK(algo("door-td3", "tau").is_null());
  // T_task per algorithm group: SM on Push 250k, OM on Push 150k, SAC on Lift 200k.
  CHECK(config("push-sm").at("trainer").at("total_timesteps") == 250000);
  CHECK(config("push-om").at("trainer").at("total_timesteps") == 150000);
  CHECK(config("lift-sac").at("trainer").at("total_timesteps") == 200000);
  // Demonstrations: MCAC's counts per task, for every algorithm.
  CHECK(config("push-td3").at("trainer").at("demo_episodes") == 500);
  CHECK(config("navigation-cm").at("trainer").at("demo_episodes") == 20);
  CHECK(algo("door-td3", "use_demos") == true);
}
