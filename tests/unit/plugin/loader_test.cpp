// The loader refuses every kind of bad library with a message naming the file and the reason,
// and never crashes; good libraries load and create working instances.
#include <catch2/catch.hpp>

#include <siglab/plugin/instances.hpp>
#include <siglab/plugin/registry.hpp>
#include "process.hpp"

#include <filesystem>
#include <limits>
#include <optional>

using siglab::plugin::Registry;

namespace {
const std::string kFixtures = SIGLAB_TEST_FIXTURE_DIR;
const std::string kPlugins = SIGLAB_TEST_PLUGIN_DIR;

std::string refusal(const std::string& fixture_dir) {
  Registry r;
  r.scan_directory(kFixtures + "/" + fixture_dir);
  REQUIRE(r.components().empty());
  REQUIRE(r.rejected().size() == 1);
  return r.rejected()[0].reason;
}
}  // namespace

TEST_CASE("the built-in plugins load with their components", "[loader]") {
  Registry r;
  r.scan_directory(kPlugins);
  CHECK(r.rejected().empty());
  CHECK(r.find(SIGLAB_KIND_ENV, "pendulum").version() == "1.0.0");
  CHECK(r.find(SIGLAB_KIND_ALGORITHM, "random").library->sha256().size() == 64);
}

TEST_CASE("a plugin of a newer ABI major is refused, saying which versions", "[loader]") {
  const std::string why = refusal("abi_too_new");
  CHECK_THAT(why, Catch::Contains("fixture_abi_too_new.so: the plugin descriptor has ABI version 2.0, this siglab needs 1.x (it is 1.3)"));
  CHECK_THAT(why, Catch::Contains("upgrade siglab"));
}

TEST_CASE("a plugin of an older ABI major is refused", "[loader]") {
  CHECK_THAT(refusal("abi_too_old"), Catch::Contains("ABI version 0.3, this siglab needs 1.x (it is 1.3) (the plugin is older: rebuild it)"));
}

TEST_CASE("a library without the entry symbol is refused before any of its code runs", "[loader]") {
  CHECK_THAT(refusal("no_entry"), Catch::Contains("fixture_no_entry.so: not a siglab plugin: it does not export siglab_plugin_entry"));
}

TEST_CASE("a file that is not a shared library at all is refused", "[loader]") {
  siglab::test::TempDir dir("garbage");
  siglab::test::write_file(dir.file("garbage.so"), "this is not an ELF file\n");
  Registry r;
  r.scan_directory(dir.path());
  REQUIRE(r.rejected().size() == 1);
  CHECK_THAT(r.rejected()[0].reason, Catch::Contains("garbage.so: not a loadable shared library"));
}

TEST_CASE("a function table smaller than the ABI needs is refused", "[loader]") {
  CHECK_THAT(refusal("table_too_small"),
             Catch::Contains("component 'short-env''s env table is 8 bytes, ABI 1.3 needs at least"));
}

TEST_CASE("a plugin that declines the host's ABI is refused", "[loader]") {
  CHECK_THAT(refusal("declines_host"), Catch::Contains("the plugin declined this siglab's ABI version 1.3"));
}

TEST_CASE("a duplicate component name is refused, naming the library that has it", "[loader]") {
  Registry r;
  r.scan_directory(kPlugins);
  r.scan_directory(kFixtures + "/duplicate");
  REQUIRE(r.rejected().size() == 1);
  CHECK_THAT(r.rejected()[0].reason, Catch::Contains("duplicate component name 'pendulum' (env, already provided by"));
  CHECK_THAT(r.rejected()[0].reason, Catch::Contains("siglab_pendulum.so"));
  CHECK(r.find(SIGLAB_KIND_ENV, "pendulum").version() == "1.0.0");  // the first one stays
}

TEST_CASE("an unknown name lists what is available and what was refused", "[loader]") {
  Registry r;
  r.scan_directory(kPlugins);
  r.scan_directory(kFixtures + "/abi_too_new");
  try {
    r.find(SIGLAB_KIND_ALGORITHM, "sacc");
    FAIL("no error");
  } catch (const siglab::plugin::PluginError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("unknown algorithm 'sacc' (available: "));
    CHECK_THAT(e.what(), Catch::Contains("random"));
    CHECK_THAT(e.what(), Catch::Contains("refused: "));
  }
}

TEST_CASE("instances: a refusing constructor's reason reaches the host and errors carry the plugin's text", "[loader]") {
  Registry r;
  r.scan_directory(kFixtures + "/failing");
  const auto& picky = r.find(SIGLAB_KIND_ENV, "picky");
  CHECK_THROWS_WITH(siglab::plugin::EnvInstance(picky, R"({"width": 11})", 1, nullptr),
                    "env 'picky': width 11 is too wide for picky (max 10)");
  siglab::plugin::EnvInstance env(picky, R"({"width": 1})", 1, nullptr);
  CHECK(env.spec().obs_dim == 1);
  float obs[1];
  env.reset(1, obs);
  const float bad[1] = {std::numeric_limits<float>::quiet_NaN()};
  CHECK_THROWS_WITH(env.step(bad, obs), Catch::Contains("env 'picky': step: step: action holds NaN or Inf"));
  const float good[1] = {0.25f};
  env.step(good, obs);
  CHECK(obs[0] == 0.25f);
}

TEST_CASE("an instance keeps its library loaded after the registry is gone", "[loader]") {
  std::optional<siglab::plugin::EnvInstance> env;
  {
    Registry r;
    r.scan_directory(kPlugins);
    env.emplace(r.find(SIGLAB_KIND_ENV, "pendulum"), R"({"g": 10.0, "horizon": 200})", 7, nullptr);
  }
  float obs[3];
  env->reset(3, obs);
  const float act[1] = {0.0f};
  const auto result = env->step(act, obs);
  CHECK(result.reward <= 0.0f);
}
