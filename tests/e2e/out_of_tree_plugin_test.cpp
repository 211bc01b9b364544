// docs/plugins.md made real: install siglab, build examples/plugin-template against the installed
// package with CMake in a separate tree, load it with the installed host and run it.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "sqlite_rows.hpp"

using namespace siglab::test;

TEST_CASE("a plugin built outside the tree against the install loads and runs", "[e2e][install]") {
  TempDir dir("oot");
  const std::string cmake = SIGLAB_TEST_CMAKE;
  const std::string prefix = dir.file("prefix"), build = dir.file("build");
  Result r = run({cmake, "--install", SIGLAB_TEST_BINARY_DIR, "--prefix", prefix});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  r = run({cmake, "-S", kSource + "/examples/plugin-template", "-B", build, "-DCMAKE_PREFIX_PATH=" + prefix,
           "-DCMAKE_BUILD_TYPE=Release"});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  r = run({cmake, "--build", build});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  // Exactly one exported symbol, as the helper promises.
  r = shell("nm -D --defined-only " + build + "/template_algorithm.so | grep -c ' T '");
  CHECK(r.out == "1\n");

  const std::string host = prefix + "/bin/siglab";
  r = run({host, "plugins", "--plugin-dir", build});
  INFO(r.out);
  CHECK_THAT(r.out, Catch::Contains("algorithm  template"));
  CHECK_THAT(r.out, Catch::Contains("env        pendulum"));  // the installed built-ins come along
  write_file(dir.file("run.json"), R"({"env": {"name": "pendulum"}, "algorithm": {"name": "template"},
      "trainer": {"total_timesteps": 1500, "log_every": 500, "eval_every": 500, "eval_episodes": 1}})");
  r = run({host, "run", dir.file("run.json"), "--db", dir.file("t.db"), "--plugin-dir", build});
  INFO(r.out);
  CHECK(r.exit_code == 0);
  CHECK(query_one(dir.file("t.db"), "SELECT status FROM runs") == "finished");
  CHECK(query_one(dir.file("t.db"), "SELECT count(*) > 0 FROM scalars WHERE key = 'template/batch_reward'") == "1");
}
