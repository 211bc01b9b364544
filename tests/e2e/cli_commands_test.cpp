// siglab plugins and siglab query as a user runs them.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "sqlite_rows.hpp"

#include <nlohmann/json.hpp>

using namespace siglab::test;

TEST_CASE("siglab plugins lists the built-ins and shows refused libraries with the reason", "[e2e]") {
  const Result r = run_siglab({"plugins", "--plugin-dir", std::string(SIGLAB_TEST_FIXTURE_DIR) + "/abi_too_new"});
  INFO(r.out);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("env        pendulum"));
  CHECK_THAT(r.out, Catch::Contains("algorithm  random"));
  CHECK_THAT(r.out, Catch::Contains("refused: "));
  CHECK_THAT(r.out, Catch::Contains("ABI version 2.0, this siglab needs 1.x (it is 1.3)"));
}

TEST_CASE("siglab plugins says on stderr that libraries were refused, and --strict exits 2", "[e2e]") {
  const std::string refused_dir = std::string(SIGLAB_TEST_FIXTURE_DIR) + "/abi_too_new";
  Result r = run_siglab({"plugins", "--plugin-dir", refused_dir});
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("siglab plugins: 1 library was refused"));
  r = run_siglab({"plugins", "--strict", "--plugin-dir", refused_dir});
  INFO(r.out);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("--strict: exit code 2"));
  r = run_siglab({"plugins", "--strict", "--json", "--plugin-dir", refused_dir});
  CHECK(r.exit_code == 2);
  // Nothing refused: --strict changes nothing, and stderr stays quiet.
  r = run_siglab({"plugins", "--strict"});
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, !Catch::Contains("refused"));
}

TEST_CASE("siglab plugins --json gives each component's schema", "[e2e]") {
  const Result r = run_siglab({"plugins", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  bool found = false;
  for (const auto& c : j["components"])
    if (c["name"] == "pendulum") {
      found = true;
      CHECK(c["config_schema"]["properties"]["g"]["default"] == 10.0);
      CHECK(c["kind"] == "env");
    }
  CHECK(found);
}

TEST_CASE("siglab query prints a table or CSV and cannot write", "[e2e]") {
  TempDir dir("query");
  const std::string db = dir.file("q.db");
  REQUIRE(run_siglab({"run", write_config(dir, kShortRun), "--db", db, "--quiet"}).exit_code == 0);
  Result r = run_siglab({"query", "--db", db, "SELECT run_id, status FROM runs"});
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("run_id  status"));
  CHECK_THAT(r.out, Catch::Contains("1       finished"));
  CHECK_THAT(r.out, Catch::Contains("(1 row)"));
  r = run_siglab({"query", "--db", db, "--csv", "SELECT kind, count(*) AS n FROM episodes GROUP BY kind ORDER BY kind"});
  CHECK(r.out == "kind,n\neval,6\ntrain,15\n");
  r = run_siglab({"query", "--db", db, "DELETE FROM runs"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("siglab query only reads"));
  CHECK(query_one(db, "SELECT count(*) FROM runs") == "1");
  r = run_siglab({"query", "--db", dir.file("missing.db"), "SELECT 1"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("missing.db: no such database file"));
  r = run_siglab({"query", "--db", db, "SELEC oops"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("syntax error"));
}

TEST_CASE("every command has --help", "[e2e]") {
  for (const char* cmd : {"plugins", "run", "query", "demo", "render"}) {
    const Result r = run_siglab({cmd, "--help"});
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("Usage"));
  }
}

TEST_CASE("siglab demo runs the demonstrator, reports it and records kind demo episodes", "[e2e][demo]") {
  TempDir dir("demo");
  const std::string db = dir.file("d.db");
  Result r = run_siglab({"demo", "--env", "navigation", "--episodes", "10", "--seed", "2", "--db", db});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("navigation demonstrator, 10 episodes (seed 2): success rate 1.00"));
  CHECK(query_one(db, "SELECT count(*) || ':' || sum(success) FROM episodes WHERE kind = 'demo'") == "10:10");
  CHECK(query_one(db, "SELECT algorithm || ':' || env || ':' || status FROM runs") == "demonstrator:navigation:finished");
  r = run_siglab({"demo", "--env", "pendulum", "--episodes", "2"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("env 'pendulum' has no scripted demonstrator"));
  r = run_siglab({"demo", "--env", "push", "--set", "horizon=-3"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("env.config.horizon"));
}

TEST_CASE("siglab render draws an episode as SVG from above and the side", "[e2e][render]") {
  TempDir dir("render");
  Result r = run_siglab({"render", "--env", "extraction", "--policy", "demo", "--seed", "3", "--out", dir.file("e.svg")});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("success"));
  const std::string svg = read_file(dir.file("e.svg"));
  CHECK(svg.rfind("<svg", 0) == 0);
  auto count = [&](const std::string& needle) {
    size_t n = 0;
    for (size_t p = svg.find(needle); p != std::string::npos; p = svg.find(needle, p + 1)) ++n;
    return n;
  };
  CHECK(count("<polygon points='") >= 10 * 5);  // table, blocks, fingers: in 5 snapshots, 2 views
  CHECK(count("fill='#d62728'") >= 10);         // the red (target) block in every panel
  CHECK(count("from above") == 5);
  r = run_siglab({"render", "--env", "pendulum", "--out", dir.file("p.svg")});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("does not offer siglab.env.scene/1"));
  r = run_siglab({"render", "--env", "push", "--policy", "clever", "--out", dir.file("x.svg")});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("--policy: 'clever' is not one of demo, random"));
}

TEST_CASE("the arm tasks' demonstrators run through siglab demo and render", "[e2e][demo][arm]") {
  TempDir dir("arm");
  for (const char* env : {"lift", "door"}) {
    Result r = run_siglab({"demo", "--env", env, "--episodes", "5", "--seed", "4"});
    INFO(r.out);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("success rate 1.00"));
    r = run_siglab({"render", "--env", env, "--out", dir.file(std::string(env) + ".svg")});
    CHECK(r.exit_code == 0);
    CHECK(read_file(dir.file(std::string(env) + ".svg")).find("fill='#3b6fc4'") != std::string::npos);  // the arm
  }
}
