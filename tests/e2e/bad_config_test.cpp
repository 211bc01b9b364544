// Bad input: one clear error naming the key or file, exit code 2, and the database untouched.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "sqlite_rows.hpp"

#include <filesystem>

using namespace siglab::test;

namespace {

// Runs siglab with args against a database that already holds one finished run, and checks that
// the command failed with exit code 2, said `expected`, and left the database byte for byte.
void expect_refused(const std::vector<std::string>& args, const std::string& expected) {
  TempDir dir("badcfg");
  const std::string db = dir.file("keep.db");
  REQUIRE(run_siglab({"run", write_config(dir, kShortRun, "good.json"), "--db", db, "--quiet"}).exit_code == 0);
  const std::string before = read_file(db);
  std::vector<std::string> full = args;
  full.insert(full.end(), {"--db", db});
  const Result r = run_siglab(full);
  INFO(r.out);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains(expected));
  CHECK(read_file(db) == before);
  CHECK(query_one(db, "SELECT count(*) FROM runs") == "1");
  // And nothing is created where no database was.
  full.back() = dir.file("new.db");
  const Result fresh = run_siglab(full);
  CHECK(fresh.exit_code == 2);
  CHECK(!std::filesystem::exists(dir.file("new.db")));
}

std::string with(const std::string& trainer_json) {
  return std::string(R"({"env": {"name": "pendulum"}, "algorithm": {"name": "random"}, )") + trainer_json + "}";
}

}  // namespace

TEST_CASE("a missing config file is named", "[e2e][bad-config]") {
  expect_refused({"run", "/nonexistent/run.json"}, "siglab run: /nonexistent/run.json: cannot open config file");
}

TEST_CASE("malformed JSON is named with its file", "[e2e][bad-config]") {
  TempDir d("json");
  write_file(d.file("broken.json"), "{\"env\": ");
  expect_refused({"run", d.file("broken.json")}, d.file("broken.json") + ": not valid JSON");
}

TEST_CASE("an unknown top-level or trainer key is named", "[e2e][bad-config]") {
  TempDir d("keys");
  expect_refused({"run", write_config(d, with(R"("trainr": {})"))}, "trainr: unknown key (known: ");
  expect_refused({"run", write_config(d, with(R"("trainer": {"eval_evry": 5})"))}, "trainer.eval_evry: unknown key");
}

TEST_CASE("a wrong type is named with what was expected", "[e2e][bad-config]") {
  TempDir d("types");
  expect_refused({"run", write_config(d, with(R"("trainer": {"total_timesteps": "many"})"))},
                 "trainer.total_timesteps: expected integer, got string \"many\"");
}

TEST_CASE("an unknown plugin name lists the available ones", "[e2e][bad-config]") {
  TempDir d("names");
  expect_refused({"run", write_config(d, R"({"env": {"name": "pendulm"}, "algorithm": {"name": "random"}})")},
                 "unknown env 'pendulm' (available: pendulum");
  expect_refused({"run", write_config(d, R"({"env": {"name": "pendulum"}, "algorithm": {"name": "sacc"}})")},
                 "unknown algorithm 'sacc' (available: ");
}

TEST_CASE("a key the plugin's schema does not declare is named with its full path", "[e2e][bad-config]") {
  TempDir d("plugin-keys");
  expect_refused({"run", write_config(d, R"({"env": {"name": "pendulum", "config": {"gravity": 9.8}}, "algorithm": {"name": "random"}})")},
                 "env.config.gravity: unknown key (known: g, horizon)");
  expect_refused({"run", write_config(d, R"({"env": {"name": "pendulum", "config": {"horizon": 0}}, "algorithm": {"name": "random"}})")},
                 "env.config.horizon: 0 is below the minimum 1");
}

TEST_CASE("a value the plugin refuses in its constructor reaches the user", "[e2e][bad-config]") {
  TempDir d("picky");
  expect_refused({"run", write_config(d, R"({"env": {"name": "picky", "config": {"width": 11}}, "algorithm": {"name": "random"}})"),
                  "--plugin-dir", std::string(SIGLAB_TEST_FIXTURE_DIR) + "/failing"},
                 "env 'picky': width 11 is too wide for picky (max 10)");
}

TEST_CASE("a malformed --set is refused", "[e2e][bad-config]") {
  TempDir d("set");
  expect_refused({"run", write_config(d, kShortRun), "--set", "trainer.total_timesteps"}, "expected key=value");
  expect_refused({"run", write_config(d, kShortRun), "--set", "trainer.total_timesteps=-5"},
                 "trainer.total_timesteps: -5 is below the minimum 1");
}
