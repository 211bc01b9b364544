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
  CHECK_THAT(r.out, Catch::Contains("ABI version 2.0, this siglab needs 1.0"));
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
  CHECK_THAT(r.out, Catch::Contains("readonly"));
  CHECK(query_one(db, "SELECT count(*) FROM runs") == "1");
  r = run_siglab({"query", "--db", dir.file("missing.db"), "SELECT 1"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("missing.db: no such database file"));
  r = run_siglab({"query", "--db", db, "SELEC oops"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("syntax error"));
}

TEST_CASE("every command has --help", "[e2e]") {
  for (const char* cmd : {"plugins", "run", "query"}) {
    const Result r = run_siglab({cmd, "--help"});
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("Usage"));
  }
}
