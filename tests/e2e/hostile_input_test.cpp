// The host probed as a careless or hostile user would (issue 18): every example of a class that
// once lost data, crashed, gave a silently wrong result or an unhelpful message, checked.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "sqlite_rows.hpp"

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>

#include <filesystem>
#include <fstream>

using namespace siglab::test;
namespace fs = std::filesystem;

namespace {

const std::string kFixtures = std::string(SIGLAB_TEST_FIXTURE_DIR) + "/failing";

// A database holding one finished run, and its bytes.
struct Keep {
  TempDir dir;
  std::string db, bytes;
  explicit Keep(const std::string& tag) : dir(tag), db(dir.file("keep.db")) {
    REQUIRE(run_siglab({"run", write_config(dir, kShortRun, "good.json"), "--db", db, "--quiet"}).exit_code == 0);
    bytes = read_file(db);
  }
};

Result refused(const std::vector<std::string>& args, const std::string& expected) {
  const Result r = run_siglab(args);
  INFO(r.out);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains(expected));
  return r;
}

std::string fixture_run(const std::string& env, const std::string& algorithm, const std::string& trainer_extra = "") {
  return R"({"experiment": "hostile", "seed": 2, "env": )" + env + R"(, "algorithm": )" + algorithm +
         R"(, "trainer": {"total_timesteps": 1000, "random_steps": 50, "eval_every": 0, "eval_episodes": 1, "log_every": 100)" +
         trainer_extra + "}}";
}

}  // namespace

TEST_CASE("no command writes over its input database or any SQLite file", "[e2e][hostile]") {
  Keep k("overwrite");
  refused({"report", "--db", k.db, "--out", k.db}, "refusing to write over it");
  CHECK(read_file(k.db) == k.bytes);
  // Another database is no output either, for report, render and sweep expand alike.
  const std::string other = k.dir.file("other.db");
  fs::copy_file(k.db, other);
  refused({"report", "--db", k.db, "--out", other}, "is an SQLite database");
  refused({"render", "--env", "navigation", "--out", other}, "is an SQLite database");
  write_file(k.dir.file("sweep.json"), R"({"base": "good.json", "axes": {"seed": [1, 2]}})");
  refused({"sweep", "expand", k.dir.file("sweep.json"), "--out", other}, "is an SQLite database");
  CHECK(read_file(other) == k.bytes);
  refused({"merge", k.db, k.db}, "is also given as an input");
  CHECK(read_file(k.db) == k.bytes);
}

TEST_CASE("deep nesting, huge integers and out-of-range numbers are named, never followed", "[e2e][hostile]") {
  Keep k("limits");
  const std::string deep = k.dir.file("deep.json");
  write_file(deep, std::string(100000, '[') + std::string(100000, ']'));
  refused({"run", deep, "--db", k.db}, "nested deeper than 64 levels");
  refused({"run", k.dir.file("good.json"), "--db", k.db, "--set", "env.config=" + std::string(1000, '[') + std::string(1000, ']')},
          "nested deeper than 64 levels");
  const std::string good = k.dir.file("good.json");
  refused({"run", good, "--db", k.db, "--set", "trainer.total_timesteps=1e20"}, "trainer.total_timesteps: 1e+20 is out of range");
  refused({"run", good, "--db", k.db, "--set", "env.config.horizon=18446744073709551615"}, "env.config.horizon: 18446744073709551615 is out of range");
  refused({"run", good, "--db", k.db, "--set", "trainer.log_every=18446744073709551615"}, "trainer.log_every: 18446744073709551615 is out of range");
  refused({"run", good, "--db", k.db, "--set", "trainer.total_timesteps=20000000000"}, "above the maximum 10000000000");
  refused({"run", good, "--db", k.db, "--seed", "-3"}, "'-3' is not a seed");
  refused({"run", good, "--db", k.db, "--set", "trainer.gamma=1e400"}, "--set trainer.gamma=1e400: not valid JSON: a number out of range");
  write_file(k.dir.file("huge.json"), R"({"env": {"name": "pendulum"}, "algorithm": {"name": "random"}, "trainer": {"gamma": 1e400}})");
  refused({"run", k.dir.file("huge.json"), "--db", k.db}, "huge.json: not valid JSON at trainer.gamma: a number out of range");
  refused({"run", good, "--db", k.db, "--set", "trainer.replay_capacity=1000000000", "--set", "trainer.imagined_capacity=1000000000"},
          "trainer.replay_capacity: the replay buffers need");
  CHECK(read_file(k.db) == k.bytes);
}

TEST_CASE("the seed given on the command line is the run's seed", "[e2e][hostile]") {
  Keep k("seed");
  REQUIRE(run_siglab({"run", k.dir.file("good.json"), "--db", k.db, "--seed", "17", "--quiet"}).exit_code == 0);
  CHECK(query_one(k.db, "SELECT seed FROM runs WHERE run_id = 2") == "17");
}

TEST_CASE("an env's NaN reward, Inf observation or undeclared reward level fails the run and names the env", "[e2e][hostile]") {
  TempDir d("env-output");
  const std::string db = d.file("env.db");
  int run = 0;
  for (const auto& [what, expected] : std::vector<std::pair<std::string, std::string>>{
           {"reward", "env 'broken': step returned a non-finite reward"},
           {"obs", "env 'broken': step returned a non-finite observation (entry 1"},
           {"level", "env 'broken': step returned reward 0.500000, which is none of the levels its spec declares"}}) {
    const std::string config = write_config(
        d, fixture_run(R"({"name": "broken", "config": {"bad_at": 237, "what": ")" + what + R"("}})", R"({"name": "random"})"),
        what + ".json");
    const Result r = run_siglab({"run", config, "--db", db, "--plugin-dir", kFixtures, "--quiet"});
    INFO(r.out);
    ++run;
    const std::string id = std::to_string(run);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.out, Catch::Contains(expected));
    CHECK(query_one(db, "SELECT status FROM runs WHERE run_id = " + id) == "failed");
    CHECK_THAT(query_one(db, "SELECT failure_reason FROM runs WHERE run_id = " + id), Catch::Contains(expected));
    // The run's env_steps is where it stopped (236 steps gave transitions; the 237th was refused),
    // not where its last progress line was (192), and never behind its own rows.
    CHECK(query_one(db, "SELECT env_steps FROM runs WHERE run_id = " + id) == "236");
    CHECK(query_one(db, "SELECT MAX(env_steps) <= 236 FROM scalars WHERE run_id = " + id) == "1");
    // Non-finite values are a NaN abort, recorded where SQL finds it.
    CHECK(query_one(db, "SELECT count(*) FROM events WHERE kind = 'nan_abort' AND run_id = " + id) ==
          (what == "level" ? "0" : "1"));
  }
}

TEST_CASE("a diverging but finite critic is an events row, and a failure when asked", "[e2e][hostile]") {
  TempDir d("divergence");
  const std::string db = d.file("div.db");
  const std::string algorithm = R"({"name": "exploding", "config": {"explode_at": 400}})";
  const std::string env = R"({"name": "broken", "config": {"bad_at": 1000000}})";  // rewards 0/1, never bad
  // Reward levels {0, 1}, gamma 0.99: |Q| beyond 10 x 1 / 0.01 = 1000 is impossible.
  const Result warned = run_siglab({"run", write_config(d, fixture_run(env, algorithm), "warn.json"), "--db", db,
                                    "--plugin-dir", kFixtures, "--quiet"});
  INFO(warned.out);
  REQUIRE(warned.exit_code == 0);
  CHECK(query_one(db, "SELECT group_concat(json_extract(payload, '$.key'), ',') FROM (SELECT payload FROM events "
                      "WHERE run_id = 1 AND kind = 'divergence' ORDER BY json_extract(payload, '$.key'))") ==
        "loss/critic,q/mean");
  CHECK(query_one(db, "SELECT MIN(timestep) FROM events WHERE run_id = 1 AND kind = 'divergence'") == "400");
  CHECK(query_one(db, "SELECT round(json_extract(payload, '$.bound'), 6) FROM events WHERE run_id = 1 AND kind = 'divergence' AND "
                      "json_extract(payload, '$.key') = 'q/mean'") == "1000.0");
  const Result failed = run_siglab({"run", write_config(d, fixture_run(env, algorithm, R"(, "divergence_fails": true)"), "fail.json"),
                                    "--db", db, "--plugin-dir", kFixtures, "--quiet"});
  INFO(failed.out);
  CHECK(failed.exit_code == 1);
  CHECK_THAT(failed.out, Catch::Contains("the algorithm diverged: "));
  CHECK(query_one(db, "SELECT status FROM runs WHERE run_id = 2") == "failed");
  CHECK(query_one(db, "SELECT count(*) FROM events WHERE run_id = 2 AND kind = 'divergence'") == "2");
  // Off with factor 0.
  REQUIRE(run_siglab({"run", write_config(d, fixture_run(env, algorithm, R"(, "divergence_factor": 0)"), "off.json"), "--db",
                      db, "--plugin-dir", kFixtures, "--quiet"}).exit_code == 0);
  CHECK(query_one(db, "SELECT count(*) FROM events WHERE run_id = 3 AND kind = 'divergence'") == "0");
}

TEST_CASE("an algorithm's NaN abort is an events row", "[e2e][hostile]") {
  TempDir d("nan-abort");
  const std::string db = d.file("nan.db");
  const std::string config = write_config(d, fixture_run(R"({"name": "pendulum"})", R"({"name": "failing", "config": {"fail_at": 300}})"));
  const Result r = run_siglab({"run", config, "--db", db, "--plugin-dir", kFixtures, "--quiet"});
  CHECK(r.exit_code == 1);
  CHECK(query_one(db, "SELECT timestep FROM events WHERE kind = 'nan_abort'") == "300");
  CHECK_THAT(query_one(db, "SELECT json_extract(payload, '$.message') FROM events WHERE kind = 'nan_abort'"),
             Catch::Contains("algorithm 'failing'"));
}

TEST_CASE("query runs one reading statement, and says so otherwise", "[e2e][hostile]") {
  Keep k("query");
  refused({"query", "--db", k.db, "SELECT 1; DROP TABLE runs"}, "one statement at a time");
  refused({"query", "--db", k.db, "VACUUM INTO '" + k.dir.file("copy.db") + "'"}, "siglab query only reads");
  CHECK(!fs::exists(k.dir.file("copy.db")));
  refused({"query", "--db", k.db, "DELETE FROM runs"}, "siglab query only reads");
  refused({"query", "--db", k.db, "-- nothing"}, "the SQL holds no statement");
  const Result ok = run_siglab({"query", "--db", k.db, "SELECT count(*) FROM runs;  -- a comment"});
  CHECK(ok.exit_code == 0);
  CHECK(read_file(k.db) == k.bytes);
}

TEST_CASE("a database that is not siglab's is refused and left untouched", "[e2e][hostile]") {
  TempDir d("foreign");
  const std::string db = d.file("foreign.db");
  REQUIRE(shell("sqlite3 " + db + " 'CREATE TABLE t(x); INSERT INTO t VALUES (1)'").exit_code == 0);
  const std::string before = read_file(db);
  refused({"run", write_config(d, kShortRun), "--db", db, "--quiet"}, "not a siglab database");
  const Result report = refused({"report", "--db", db, "--out", d.file("r.html")}, "not a siglab database");
  CHECK(std::count(report.out.begin(), report.out.end(), '\n') <= 1);  // one line, no SQL dump
  refused({"query", "--db", db, "SELECT 1"}, "not a siglab database");
  CHECK(read_file(db) == before);
  CHECK(!fs::exists(db + "-wal"));
  CHECK(!fs::exists(db + "-shm"));
  write_file(d.file("text.db"), "<html>not a database at all, but long enough to have a header</html>");
  refused({"run", write_config(d, kShortRun), "--db", d.file("text.db"), "--quiet"}, "not an SQLite database");
}

TEST_CASE("unhelpful messages made helpful", "[e2e][hostile]") {
  Keep k("messages");
  const std::string good = k.dir.file("good.json");
  refused({"run", k.dir.path(), "--db", k.db}, k.dir.path() + ": cannot open config file: it is a directory");
  write_file(k.dir.file("empty.json"), "");
  refused({"run", k.dir.file("empty.json"), "--db", k.db}, "empty.json: the file is empty");
  if (geteuid() != 0) {  // root reads any file
    write_file(k.dir.file("secret.json"), "{}");
    fs::permissions(k.dir.file("secret.json"), fs::perms::none);
    refused({"run", k.dir.file("secret.json"), "--db", k.db}, "cannot open config file: Permission denied");
  }
  refused({"run", good, "--db", ""}, "the database path is empty");
  if (geteuid() != 0) {  // root writes any file
    fs::permissions(k.db, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    const Result r = refused({"run", good, "--db", k.db}, "the file is read-only (see its permissions)");
    CHECK_THAT(r.out, !Catch::Contains("INSERT"));
    fs::permissions(k.db, fs::perms::owner_read | fs::perms::owner_write);
  }
  refused({"run", good, "--db", k.db, "--plugin-dir", k.dir.file("no-such-dir")}, "--plugin-dir " + k.dir.file("no-such-dir") + ": no such directory or file");
  // A library cut short names the truncation, not an iostream error.
  const std::string lib = std::string(SIGLAB_TEST_PLUGIN_DIR) + "/siglab_pendulum.so";
  const std::string full = read_file(lib);
  write_file(k.dir.file("cut.so"), full.substr(0, full.size() / 3));
  const Result plugins = run_siglab({"plugins", "--plugin-dir", k.dir.file("cut.so")});
  CHECK_THAT(plugins.out, Catch::Contains("cut.so: not a loadable shared library (truncated: the file has"));
  CHECK_THAT(plugins.out, !Catch::Contains("basic_ios"));
  CHECK(read_file(k.db) == k.bytes);
}

TEST_CASE("a damaged merge input is named, and the target is not blamed", "[e2e][hostile]") {
  Keep k("merge-corrupt");
  std::string damaged = k.bytes;
  REQUIRE(damaged.size() > 8192);
  // Scribble over the second page onwards (the first, with the header, stays readable).
  for (size_t i = 4096; i < damaged.size() && i < 4096 + 3000; ++i) damaged[i] = char(0x5a);
  write_file(k.dir.file("damaged.db"), damaged);
  const Result r = run_siglab({"merge", k.dir.file("target.db"), k.dir.file("damaged.db")});
  INFO(r.out);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("siglab merge: " + k.dir.file("damaged.db") + ":"));
  CHECK_THAT(r.out, !Catch::Contains("siglab merge: " + k.dir.file("target.db") + ":"));
}

TEST_CASE("one sweep cell finished in two sweep directories merges as one seed", "[e2e][hostile]") {
  TempDir d("merge-cells");
  write_file(d.file("base.json"), kShortRun);
  write_file(d.file("sweep.json"), R"({"base": "base.json", "axes": {"seed": [4]}})");
  REQUIRE(run_siglab({"sweep", "expand", d.file("sweep.json"), "--out", d.file("cells.jsonl")}).exit_code == 0);
  for (const char* where : {"a.db", "b.db"})
    REQUIRE(run_siglab({"run", "--manifest", d.file("cells.jsonl"), "--index", "0", "--db", d.file(where), "--quiet"}).exit_code == 0);
  const Result r = run_siglab({"merge", d.file("all.db"), d.file("a.db"), d.file("b.db")});
  INFO(r.out);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("1 run(s) added, 0 already present, 1 finished sweep cell(s) already finished there skipped"));
  CHECK(query_one(d.file("all.db"), "SELECT count(*) FROM runs") == "1");
  CHECK(query_one(d.file("all.db"), "SELECT MAX(n_seeds) FROM v_curve") == "1");
}

namespace {

// Every integer a schema declares, with its path, that has no maximum (arrays: their items, and
// the array itself without maxItems).
void unbounded(const nlohmann::json& schema, const std::string& path, std::vector<std::string>& out) {
  if (!schema.is_object()) return;
  const auto type = schema.value("type", nlohmann::json());
  const bool integer = type == "integer" || (type.is_array() && std::find(type.begin(), type.end(), "integer") != type.end());
  if (integer && !schema.contains("maximum")) out.push_back(path);
  if (type == "array" && schema.contains("items") && !schema.contains("maxItems")) out.push_back(path + " (maxItems)");
  if (schema.contains("items")) unbounded(schema["items"], path + "[]", out);
  if (schema.contains("properties"))
    for (const auto& [key, p] : schema["properties"].items()) unbounded(p, path.empty() ? key : path + "." + key, out);
}

}  // namespace

TEST_CASE("every integer of the run config and of every plugin's schema has a maximum", "[e2e][hostile]") {
  std::vector<std::string> missing;
  unbounded(nlohmann::json::parse(read_file(kSource + "/schemas/run-config.schema.json")), "run", missing);
  const Result r = run_siglab({"plugins", "--json"});
  REQUIRE(r.exit_code == 0);
  const auto listing = nlohmann::json::parse(r.out);
  size_t components = 0;
  for (const auto& c : listing.at("components")) {
    unbounded(c.at("config_schema"), c.at("kind").get<std::string>() + " " + c.at("name").get<std::string>(), missing);
    ++components;
  }
  CHECK(components >= 13);  // the built-in ones: 6 algorithms, 6 envs, SIG
  INFO("integers without a maximum:");
  for (const auto& m : missing) INFO(m);
  CHECK(missing.empty());
}
