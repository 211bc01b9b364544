// The manifest: lines round-trip, cell I is line I, and an edited line is refused.
#include <catch2/catch.hpp>

#include "process.hpp"
#include <siglab/run/json_schema.hpp>
#include <siglab/sweep/manifest.hpp>

#include <fstream>

using nlohmann::json;
using namespace siglab::sweep;

namespace {

std::vector<Cell> cells() {
  const json sweep = json::parse(R"({"base": {"env": {"name": "pendulum"}, "algorithm": {"name": "random"}},
                                     "axes": {"seed": [1, 2, 3]}})");
  return expand(sweep, ".", "m.json");
}

}  // namespace

TEST_CASE("a manifest reads back cell by cell", "[sweep]") {
  siglab::test::TempDir dir("manifest");
  const auto path = dir.file("m.jsonl");
  const auto written = cells();
  write_manifest(path, written);
  const auto read = read_manifest(path);
  REQUIRE(read.size() == 3);
  for (size_t i = 0; i < 3; ++i) {
    CHECK(read[i].key == written[i].key);
    CHECK(read[i].config == written[i].config);
    CHECK(read[i].overrides == written[i].overrides);
    const Cell one = read_manifest_cell(path, i);
    CHECK(one.index == i);
    CHECK(one.key == written[i].key);
  }
  CHECK_THROWS_WITH(read_manifest_cell(path, 3), Catch::Contains("no cell 3"));
}

TEST_CASE("an edited manifest line is refused: its key no longer names its config", "[sweep]") {
  siglab::test::TempDir dir("manifest");
  const auto path = dir.file("m.jsonl");
  auto c = cells();
  c[1].config["seed"] = 99;
  write_manifest(path, c);
  CHECK_NOTHROW(read_manifest_cell(path, 0));
  CHECK_THROWS_WITH(read_manifest_cell(path, 1), Catch::Contains("m.jsonl:2") && Catch::Contains("edited"));
  siglab::test::write_file(path, "not json\n");
  CHECK_THROWS_AS(read_manifest_cell(path, 0), siglab::run::ConfigError);
}
