// experiments/paper/algorithms/ holds the seed-1 cells of algorithms.sweep.json: the files and the
// sweep (with paper.rules.json) must agree, and they carry the spec's per-task values.
#include <catch2/catch.hpp>

#include <siglab/run/run_config.hpp>
#include <siglab/sweep/sweep_file.hpp>

#include <filesystem>
#include <vector>
#include <map>
#include <set>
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

namespace {
// Paper table 1 and section 5 (f_less), restated here on purpose: the sweeps take them from
// experiments/paper/sig.rules.json, and this test is the independent check of that file.
struct Table1 {
  double r_max, eps, tau, f_less;
};
const std::map<std::string, Table1> kTable1 = {{"lift", {0.25, 0.7, 0.1, 0.004}},
                                               {"door", {0.25, 0.8, 0.1, 0.004}},
                                               {"extraction", {0.125, 0.25, 0.1, 0.004}},
                                               {"push", {0.1, 0.25, 0.2, 0.008}},
                                               {"navigation", {0.125, 0.5, 0.2, 0.008}}};

void check_sig_cell(const nlohmann::json& config, const std::string& where) {
  const std::string task = config.at("env").at("name");
  INFO(where << " task " << task);
  REQUIRE(kTable1.count(task) == 1);
  const Table1& t = kTable1.at(task);
  const auto& g = config.at("generator").at("config");
  CHECK(g.at("r_max").get<double>() == Approx(t.r_max));
  CHECK(g.at("eps").get<double>() == Approx(t.eps));
  CHECK(g.at("tau").get<double>() == Approx(t.tau));
  CHECK(g.at("k_consecutive") == 1000);
  CHECK(config.at("trainer").at("schedule").at("f_less").get<double>() == Approx(t.f_less));
}
}  // namespace

TEST_CASE("every cell of the reduced-scale sweeps runs 64/64 networks, whichever algorithm it names",
          "[sweep][paper]") {
  int cells = 0;
  for (const char* file : {"reduced/table2.sweep.json", "reduced/ablations.sweep.json", "reduced/avm-schedule.sweep.json"}) {
    std::set<std::string> algorithms;
    for (const auto& cell : sweep::expand_file(kPaper + file)) {
      INFO(file << " cell " << sweep::describe(cell));
      const auto& a = cell.config.at("algorithm");
      algorithms.insert(a.at("name").get<std::string>());
      CHECK(a.at("config").value("hidden", nlohmann::json()) == nlohmann::json::array({64, 64}));
      const auto& g = cell.config.value("generator", nlohmann::json());
      if (g.is_object()) CHECK(g.at("config").value("hidden", nlohmann::json()) == nlohmann::json::array({64, 64}));
      ++cells;
    }
    // table2's GQE cells are what the check is for: a cell naming another plugin than the base's
    // starts from that plugin's own config.
    if (std::string(file) == "reduced/table2.sweep.json") CHECK(algorithms.count("gqe") == 1);
  }
  CHECK(cells == 54 + 33 + 3);
}

TEST_CASE("every SIG cell of every paper sweep runs table 1's settings for its task", "[sweep][paper][sig]") {
  int sweeps = 0, sig_cells = 0, less_cells = 0;
  // The paper's sweeps, and the MBPO head-to-head's SIG cells (experiments/mbpo).
  std::vector<std::filesystem::directory_entry> files;
  for (const std::string& dir : {kPaper, std::string(SIGLAB_TEST_SOURCE_DIR) + "/experiments/mbpo/"})
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) files.push_back(entry);
  for (const auto& entry : files) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 11 || name.substr(name.size() - 11) != ".sweep.json") continue;
    ++sweeps;
    for (const auto& cell : sweep::expand_file(entry.path().string())) {
      const auto& g = cell.config.value("generator", nlohmann::json());
      if (g.is_object() && g.value("name", "") == "sig") {
        check_sig_cell(cell.config, name + " cell " + sweep::describe(cell));
        ++sig_cells;
      } else if (cell.config.at("trainer").at("schedule").value("mode", "") == "fixed") {
        // "Algo (Less Interact)": no generator, f_less 4e-3 on every task (paper section 5).
        CHECK(cell.config.at("trainer").at("schedule").at("f_less").get<double>() == Approx(0.004));
        ++less_cells;
      }
    }
  }
  CHECK(sweeps >= 7);  // the five paper sweeps, those under reduced/ and the head-to-head
  CHECK(sig_cells > 0);
  CHECK(less_cells > 0);
  // The standalone per-task configs agree with table 1 too.
  for (const auto& [task, t] : kTable1)
    for (const char* variant : {"-sac-sig.json", "-sac-sig-fixed.json", "-sac-sig-noavm.json"})
      check_sig_cell(run::load_json_file(kPaper + task + variant), task + variant);
}
