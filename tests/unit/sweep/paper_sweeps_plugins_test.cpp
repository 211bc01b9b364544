// Every cell of every paper sweep is accepted by the built-in plugins' own config readers (the
// host checks only its own keys when a sweep expands; a plugin's keys would fail at run time).
#include <catch2/catch.hpp>

#include "cql.hpp"
#include "gqe.hpp"
#include "oefd.hpp"
#include "sig_config.hpp"
#include <siglab/sweep/sweep_file.hpp>

#include <functional>
#include <map>
#include <string>

using namespace siglab;

TEST_CASE("the paper sweeps' algorithm and generator configs are valid for their plugins", "[sweep][paper]") {
  const std::map<std::string, std::function<void(const nlohmann::json&)>> readers = {
      {"sac", [](const nlohmann::json& j) { algorithms::SacConfig::from_json(j); }},
      {"td3", [](const nlohmann::json& j) { algorithms::Td3Config::from_json(j); }},
      {"gqe", [](const nlohmann::json& j) { algorithms::GqeConfig::from_json(j); }},
      {"oefd", [](const nlohmann::json& j) { algorithms::OefdConfig::from_json(j); }},
      {"cql", [](const nlohmann::json& j) { algorithms::CqlConfig::from_json(j); }}};
  const std::string dir = std::string(SIGLAB_TEST_SOURCE_DIR) + "/experiments/paper/";
  int cells = 0;
  for (const char* sweep : {"table2", "switch-ablation", "avm-ablation", "less-interact", "algorithms", "reduced/table2",
                            "reduced/ablations", "reduced/avm-schedule"}) {
    for (const auto& cell : sweep::expand_file(dir + sweep + ".sweep.json")) {
      INFO(sweep << ": " << sweep::describe(cell));
      const nlohmann::json& algorithm = cell.config.at("algorithm");
      const std::string name = algorithm.at("name");
      REQUIRE(readers.count(name));
      CHECK_NOTHROW(readers.at(name)(algorithm.value("config", nlohmann::json::object())));
      const nlohmann::json& generator = cell.config.at("generator");
      if (!generator.is_null()) {
        CHECK(generator.at("name") == "sig");
        CHECK_NOTHROW(sig::SigConfig::from_json(generator.value("config", nlohmann::json::object())));
      }
      ++cells;
    }
  }
  CHECK(cells == 500 + 225 + 135 + 225 + 150 + 54 + 33 + 3);
}
