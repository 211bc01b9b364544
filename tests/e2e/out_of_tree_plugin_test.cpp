// docs/plugins.md made real: install siglab, build examples/plugin-template, examples/nn-algorithm
// (on the installed siglab::nn and siglab::rl) and examples/generator-template against the
// installed package with CMake in separate trees, load them with the installed host and run them.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "sqlite_rows.hpp"

#include <filesystem>

using namespace siglab::test;

namespace {

// Configures and builds examples/<example> against the install at prefix, into build.
void build_example(const std::string& example, const std::string& prefix, const std::string& build) {
  const std::string cmake = SIGLAB_TEST_CMAKE;
  Result r = run({cmake, "-S", kSource + "/examples/" + example, "-B", build, "-DCMAKE_PREFIX_PATH=" + prefix,
                  "-DCMAKE_BUILD_TYPE=Release"});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  r = run({cmake, "--build", build});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
}

}  // namespace

TEST_CASE("a plugin built outside the tree against the install loads and runs", "[e2e][install]") {
  TempDir dir("oot");
  const std::string cmake = SIGLAB_TEST_CMAKE;
  const std::string prefix = dir.file("prefix"), build = dir.file("build");
  Result r = run({cmake, "--install", SIGLAB_TEST_BINARY_DIR, "--prefix", prefix});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  // The run-config schema and the example configs travel with the install.
  CHECK(std::filesystem::exists(prefix + "/share/siglab/schemas/run-config.schema.json"));
  CHECK(std::filesystem::exists(prefix + "/share/siglab/experiments/quickstart.json"));
  build_example("plugin-template", prefix, build);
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

TEST_CASE("an algorithm on the installed siglab::nn and siglab::rl and a generator built outside the tree run together",
          "[e2e][install]") {
  TempDir dir("oot-nn");
  const std::string cmake = SIGLAB_TEST_CMAKE;
  const std::string prefix = dir.file("prefix"), algo = dir.file("algo"), gen = dir.file("gen");
  Result r = run({cmake, "--install", SIGLAB_TEST_BINARY_DIR, "--prefix", prefix});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  build_example("nn-algorithm", prefix, algo);
  build_example("generator-template", prefix, gen);

  const std::string host = prefix + "/bin/siglab";
  write_file(dir.file("run.json"), R"({"env": {"name": "pendulum"},
      "algorithm": {"name": "ddpg", "config": {"hidden": [32, 32], "batch_size": 32}},
      "generator": {"name": "template-generator", "config": {"ready_loss": 1000}},
      "trainer": {"total_timesteps": 1200, "random_steps": 200, "log_every": 400, "eval_every": 600,
                  "eval_episodes": 1}})");
  r = run({host, "run", dir.file("run.json"), "--db", dir.file("t.db"), "--plugin-dir", algo, "--plugin-dir", gen});
  INFO(r.out);
  CHECK(r.exit_code == 0);
  const std::string db = dir.file("t.db");
  CHECK(query_one(db, "SELECT status FROM runs") == "finished");
  // The networks trained (finite losses reported) and the generator's trajectories were used.
  CHECK(query_one(db, "SELECT count(*) > 0 FROM scalars WHERE key = 'ddpg/critic_loss'") == "1");
  CHECK(query_one(db, "SELECT count(*) > 0 FROM scalars WHERE key = 'template_generator/model_loss'") == "1");
  CHECK(query_one(db, "SELECT max(value) > 0 FROM scalars WHERE key = 'buffer/imagined'") == "1");
  CHECK(query_one(db, "SELECT max(value) > 0 FROM scalars WHERE key = 'batch/imagined_fraction'") == "1");
}
