// siglab merge as a user calls it: idempotent, checked, and loud about files it cannot merge.
#include <catch2/catch.hpp>

#include "sqlite_rows.hpp"
#include "sweep_support.hpp"

using namespace siglab::test;

TEST_CASE("siglab merge: twice adds nothing, integrity and foreign keys are checked", "[e2e][merge]") {
  TempDir dir("merge-cli");
  std::vector<std::string> files;
  for (int seed : {1, 2, 3}) {
    files.push_back(dir.file(std::to_string(seed) + ".db"));
    REQUIRE(run_siglab({"run", write_config(dir, kShortRun), "--seed", std::to_string(seed), "--db", files.back(),
                        "--quiet"}).exit_code == 0);
  }
  std::vector<std::string> args = {"merge", dir.file("all.db")};
  args.insert(args.end(), files.begin(), files.end());
  const auto first = run_siglab(args);
  REQUIRE(first.exit_code == 0);
  CHECK_THAT(first.out, Catch::Contains("3 run(s) added, 0 already present") &&
                            Catch::Contains("integrity and foreign keys ok"));
  const Rows before = query(dir.file("all.db"), "SELECT run_uuid, seed, (SELECT count(*) FROM scalars s WHERE "
                                                "s.run_id = r.run_id) FROM runs r ORDER BY run_uuid");
  const auto second = run_siglab(args);
  REQUIRE(second.exit_code == 0);
  CHECK_THAT(second.out, Catch::Contains("0 run(s) added, 3 already present"));
  CHECK(query(dir.file("all.db"), "SELECT run_uuid, seed, (SELECT count(*) FROM scalars s WHERE "
                                  "s.run_id = r.run_id) FROM runs r ORDER BY run_uuid") == before);
  CHECK(query_one(dir.file("all.db"), "PRAGMA integrity_check") == "ok");
  CHECK(query(dir.file("all.db"), "PRAGMA foreign_key_check").empty());
  // The per-run files and the merged one agree on every episode.
  CHECK(query_one(dir.file("all.db"), "SELECT count(*) FROM episodes") ==
        std::to_string(3 * std::stoi(query_one(files[0], "SELECT count(*) FROM episodes"))));

  // A file it cannot read is reported (exit 2); the others are merged anyway.
  write_file(dir.file("junk.db"), "not a database at all, just text that is long enough to be read");
  const auto bad = run_siglab({"merge", dir.file("more.db"), dir.file("junk.db"), files[0]});
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.out, Catch::Contains("junk.db"));
  CHECK(query_one(dir.file("more.db"), "SELECT count(*) FROM runs") == "1");
}
