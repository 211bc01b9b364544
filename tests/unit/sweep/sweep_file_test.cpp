// Sweep expansion: the cartesian product, the order and meaning of the axes, exclusions,
// duplicates, stable keys, and sweep files that are refused.
#include <catch2/catch.hpp>

#include <siglab/run/json_schema.hpp>
#include <siglab/sweep/run_key.hpp>
#include <siglab/sweep/sweep_file.hpp>

using nlohmann::json;
using siglab::sweep::Cell;
using siglab::sweep::expand;

namespace {

const json kBase = json::parse(R"({
  "experiment": "unit", "env": {"name": "pendulum"}, "algorithm": {"name": "random", "config": {"k": 1}},
  "trainer": {"total_timesteps": 100, "schedule": {"switch_at": 50}}})");

std::vector<Cell> grid(const json& axes, const json& extra = json::object()) {
  json sweep = {{"base", kBase}, {"axes", axes}};
  for (const auto& [k, v] : extra.items()) sweep[k] = v;
  return expand(sweep, ".", "test.sweep.json");
}

}  // namespace

TEST_CASE("a sweep expands to the cartesian product of its axes, seed turning fastest", "[sweep]") {
  const auto cells = grid({{"algorithm", {"random", "sac"}}, {"task", {"pendulum", "lift"}},
                           {"seed", {1, 2, 3}}});
  REQUIRE(cells.size() == 12);
  for (size_t i = 0; i < cells.size(); ++i) CHECK(cells[i].index == i);
  CHECK(cells[0].axes == json{{"algorithm", "random"}, {"task", "pendulum"}, {"seed", 1}});
  CHECK(cells[1].axes["seed"] == 2);
  CHECK(cells[3].axes["task"] == "lift");
  CHECK(cells[6].axes["algorithm"] == "sac");
  // Every cell is a resolved config: trainer defaults are filled in by the host's schema.
  CHECK(cells[0].config["trainer"]["eval_every"] == 1000);
  CHECK(cells[0].config["experiment"] == "unit");
}

TEST_CASE("components: the base's config is kept only for the component it belongs to", "[sweep]") {
  const auto cells = grid({{"algorithm", {"random", "sac", json{{"name", "td3"}, {"config", {{"mcac", true}}}}}}});
  REQUIRE(cells.size() == 3);
  CHECK(cells[0].config["algorithm"] == json{{"name", "random"}, {"config", {{"k", 1}}}});
  CHECK(cells[1].config["algorithm"] == json{{"name", "sac"}, {"config", json::object()}});
  CHECK(cells[2].config["algorithm"]["config"]["mcac"] == true);
  CHECK(cells[1].overrides == std::vector<std::string>{R"(algorithm={"name":"sac"})"});
}

TEST_CASE("components: the base's settings that cells naming another component lose are noted, per key",
          "[sweep]") {
  const json sweep = {{"base", kBase}, {"axes", {{"algorithm", {"random", "sac", "td3"}}, {"seed", {1, 2}}}}};
  std::vector<std::string> notes;
  expand(sweep, ".", "t.sweep.json", &notes);
  REQUIRE(notes.size() == 2);  // one per component named, each counting its cells
  CHECK(notes[0] == "t.sweep.json: 2 cell(s) name algorithm 'sac', not the base's 'random': they start from sac's "
                    "own config, so the base's settings (algorithm.config.k) do not reach them. If meant for every algorithm, "
                    "set them with a rule or an axis.");
  CHECK(notes[1].find("2 cell(s) name algorithm 'td3'") != std::string::npos);
  // A rule that sets the key for every algorithm: nothing is lost, nothing is said.
  json with_rule = sweep;
  with_rule["rules"] = json::array({{{"when", {{"algorithm", {"sac", "td3"}}}}, {"set", {{"algorithm.config.k", 1}}}}});
  notes.clear();
  expand(with_rule, ".", "t.sweep.json", &notes);
  CHECK(notes.empty());
}

TEST_CASE("generator none, switch modes, AVM and dotted keys", "[sweep]") {
  const auto cells = grid({{"generator", {"none", "sig"}},
                           {"switch", {"never", json{{"mode", "fixed"}, {"switch_at", 70}}}},
                           {"avm", {true, false}},
                           {"algorithm.config.mcac", {false, true}}});
  // none x 2 switches x 2 mcac (avm collapses: no generator to switch it off in) + sig x 2 x 2 x 2.
  REQUIRE(cells.size() == 4 + 8);
  const Cell& none_fixed = cells[2];
  CHECK(none_fixed.config["generator"].is_null());
  CHECK(none_fixed.config["trainer"]["schedule"]["mode"] == "fixed");
  CHECK(none_fixed.config["trainer"]["schedule"]["switch_at"] == 70);
  CHECK_FALSE(none_fixed.config.dump().find("avm") != std::string::npos);
  const Cell& sig = cells.back();
  CHECK(sig.config["generator"]["name"] == "sig");
  CHECK(sig.config["generator"]["config"]["avm"] == false);
  CHECK(sig.config["algorithm"]["config"]["mcac"] == true);
  // The dotted key lands on the algorithm config the base kept.
  CHECK(sig.config["algorithm"]["config"]["k"] == 1);
}

TEST_CASE("a generator.config axis applies to the cells with a generator and collapses on the others",
          "[sweep]") {
  const auto cells = grid({{"generator", {"none", "sig"}}, {"generator.config.rim", {"l1", "levels"}}});
  REQUIRE(cells.size() == 1 + 2);
  CHECK(cells[0].config["generator"].is_null());
  CHECK(cells[1].config["generator"]["config"]["rim"] == "l1");
  CHECK(cells[2].config["generator"]["config"]["rim"] == "levels");
}

TEST_CASE("exclude drops the cells that match every listed axis value", "[sweep]") {
  const auto cells = grid({{"generator", {"none", "sig"}}, {"switch", {"never", "adaptive"}}, {"seed", {1, 2}}},
                          {{"exclude", {{{"generator", "none"}, {"switch", "adaptive"}}}}});
  CHECK(cells.size() == 6);
  for (const auto& c : cells) CHECK_FALSE((c.axes["generator"] == "none" && c.axes["switch"] == "adaptive"));
}

TEST_CASE("keys are stable: the same sweep gives the same keys, a changed value another", "[sweep]") {
  const json axes = {{"algorithm", {"random", "sac"}}, {"seed", {1, 2}}};
  const auto a = grid(axes), b = grid(axes);
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) CHECK(a[i].key == b[i].key);
  CHECK(a[0].key.size() == 32);
  CHECK(a[0].key != a[1].key);
  // Key order in the text does not matter; values do.
  const json x = json::parse(R"({"b": 1, "a": {"d": 2, "c": 3}})");
  const json y = json::parse(R"({"a": {"c": 3, "d": 2}, "b": 1})");
  CHECK(siglab::sweep::run_key(x) == siglab::sweep::run_key(y));
  CHECK(siglab::sweep::run_key(x) != siglab::sweep::run_key(json::parse(R"({"b": 2, "a": {"d": 2, "c": 3}})")));
  // Golden value (FNV-1a 128 of {"seed":1}, computed independently in Python): keys must not
  // change between builds or machines, or every finished cell would run again.
  CHECK(siglab::sweep::run_key(json::parse(R"({"seed":1})")) == "cf699e59dcd11da05f38cf8c74c91a3b");
}

TEST_CASE("bad sweep files are refused with the place named", "[sweep]") {
  using Catch::Contains;
  using siglab::run::ConfigError;
  CHECK_THROWS_WITH(expand(json{{"axes", json::object()}}, ".", "s.json"), Contains("\"base\""));
  CHECK_THROWS_WITH(grid({{"colour", {"red"}}}), Contains("axes.colour: unknown axis"));
  CHECK_THROWS_WITH(grid({{"seed", json::array()}}), Contains("axes.seed must be a non-empty list"));
  CHECK_THROWS_WITH(grid({{"seed", {1}}}, {{"exclude", {{{"task", "lift"}}}}}),
                    Contains("exclude[0].task is not an axis"));
  CHECK_THROWS_WITH(grid({{"seed", {1}}}, {{"axis", 1}}), Contains("unknown key \"axis\""));
  // A cell the host's schema refuses is named by its axis values.
  CHECK_THROWS_WITH(grid({{"generator", {"none"}}, {"switch", {"adaptive"}}}),
                    Contains("cell generator=none switch=adaptive") && Contains("no generator is set"));
  CHECK_THROWS_WITH(grid({{"trainer.total_timesteps", {0}}}), Contains("trainer.total_timesteps"));
  CHECK_THROWS_AS(expand(json{{"base", "no/such/file.json"}}, "/nonexistent", "s.json"), ConfigError);
}

TEST_CASE("describe names a cell by its axis values", "[sweep]") {
  const auto cells = grid({{"algorithm", {"sac"}}, {"seed", {4}}});
  CHECK(siglab::sweep::describe(cells[0]) == "algorithm=sac seed=4");
  CHECK(siglab::sweep::describe(grid(json::object())[0]) == "(base)");
}

TEST_CASE("rules set keys per cell after the axes, a list in when means any of", "[sweep]") {
  const json rules = json::parse(R"([
    {"when": {"task": "lift", "algorithm": ["sac", "td3"]}, "set": {"trainer.total_timesteps": 200}},
    {"when": {"task": "lift"}, "set": {"trainer.schedule.switch_at": 100}}])");
  const auto cells = grid({{"algorithm", {"sac", "td3", "random"}}, {"task", {"lift", "door"}}}, {{"rules", rules}});
  REQUIRE(cells.size() == 6);
  for (const auto& c : cells) {
    INFO(siglab::sweep::describe(c));
    const bool lift = c.axes["task"] == "lift";
    const bool fast = c.axes["algorithm"] != "random";
    CHECK(c.config["trainer"]["total_timesteps"] == (lift && fast ? 200 : 100));
    CHECK(c.config["trainer"]["schedule"]["switch_at"] == (lift ? 100 : 50));
  }
  CHECK(cells[0].overrides.back() == "trainer.schedule.switch_at=100");
  CHECK_THROWS_WITH(grid({{"seed", {1}}}, {{"rules", json::parse(R"([{"when": {"task": "x"}, "set": {}}])")}}),
                    Catch::Contains("rules[0].when.task is not an axis"));
  CHECK_THROWS_WITH(grid({{"seed", {1}}}, {{"rules", json::parse(R"([{"set": {}}])")}}),
                    Catch::Contains("rules[0] must be"));
}
