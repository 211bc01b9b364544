// Storage faults injected the SQLite way: the host runs with a VFS (tests/support/
// sqlite_fault_vfs.c, LD_PRELOAD) that fails the Nth write, sync or lock of the process, for
// every N a short run reaches. Whatever the fault, the run must end with a documented exit code
// and a clear message, the file must pass integrity_check, the run must say it did not finish
// (where that could still be written), and what was committed before must be what a clean run
// of the same seed committed.
#include <catch2/catch.hpp>

#include "host.hpp"
#include "sqlite_rows.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

using namespace siglab::test;

namespace {

const std::string kFaultLib = SIGLAB_TEST_FAULT_VFS;

const char* kRun = R"({
  "experiment": "faults", "seed": 5,
  "env": {"name": "pendulum"}, "algorithm": {"name": "random"},
  "trainer": {"total_timesteps": 800, "random_steps": 800, "eval_every": 200, "eval_episodes": 1, "log_every": 100}
})";

struct Calls {
  long writes = 0, syncs = 0, locks = 0;
};

Result run_with(const TempDir& dir, const std::string& db, const std::string& fault, const std::string& counts = "") {
  std::string env = "LD_PRELOAD=" + kFaultLib + " SIGLAB_FAULT=" + fault;
  if (!counts.empty()) env += " SIGLAB_FAULT_COUNTS=" + counts;
  return shell(env + " " + kHost + " run " + dir.file("run.json") + " --db " + db + " --quiet 2>&1");
}

Calls count_calls(const TempDir& dir) {
  const std::string counts = dir.file("counts.txt");
  const Result r = run_with(dir, dir.file("reference.db"), "none", counts);
  REQUIRE(r.exit_code == 0);
  Calls c;
  std::ifstream in(counts);
  in >> c.writes >> c.syncs >> c.locks;
  return c;
}

// (key, timestep) -> value text of every scalar, and every episode row, of the file's one run.
std::map<std::string, std::string> committed(const std::string& db, const std::string& run_id = "1") {
  std::map<std::string, std::string> rows;
  for (const auto& r : query(db, "SELECT key || '@' || timestep, printf('%.17g', value) FROM scalars WHERE run_id = " + run_id))
    rows["scalar " + r[0]] = r[1];
  for (const auto& r : query(db, "SELECT kind || '@' || timestep || '#' || episode_id, printf('%.17g', return) || ' ' || "
                                 "length FROM episodes WHERE run_id = " + run_id))
    rows["episode " + r[0]] = r[1];
  return rows;
}

// One fault at call n: the checks every outcome must pass.
void check_outcome(const TempDir& dir, const std::string& fault, const std::map<std::string, std::string>& reference) {
  const std::string db = dir.file("faulted.db");
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db + suffix);
  const Result r = run_with(dir, db, fault);
  INFO("fault " << fault << ": exit " << r.exit_code << "\n" << r.out);
  // 0: SQLite absorbed the fault (a lock retried, a sync at close); 3: the storage failed.
  REQUIRE((r.exit_code == 0 || r.exit_code == 3));
  if (r.exit_code == 3) {
    CHECK_THAT(r.out, Catch::Contains("siglab run:"));
    CHECK_THAT(r.out, Catch::Contains("disk is full") || Catch::Contains("disk I/O error") ||
                          Catch::Contains("locked"));
  }
  if (!std::filesystem::exists(db)) return;  // failed before the file could be created
  REQUIRE(query_one(db, "PRAGMA integrity_check") == "ok");
  // The file stays usable: a clean run afterwards goes into it (finishing the schema if the
  // fault came while it was being made).
  struct Later {
    const TempDir& dir;
    const std::string& db;
    ~Later() {
      const Result again = run_with(dir, db, "none");
      CHECK(again.exit_code == 0);
      CHECK(query_one(db, "PRAGMA integrity_check") == "ok");
    }
  } later{dir, db};
  if (query_one(db, "PRAGMA user_version") == "0") {
    // The fault came while the schema was being made: nothing of it is half there.
    CHECK(query_one(db, "SELECT count(*) FROM sqlite_schema") == "0");
    return;
  }
  const std::string runs = query_one(db, "SELECT count(*) FROM runs");
  if (runs == "0") return;  // failed before the run's row was committed
  const std::string status = query_one(db, "SELECT status FROM runs LIMIT 1");
  if (r.exit_code == 0) {
    CHECK(status == "finished");
  } else if (status == "running") {
    // Only when not even the status could be written (a disk that stays full), and it says so.
    CHECK_THAT(r.out, Catch::Contains("could not be written"));
  } else {
    CHECK(status == "failed");
    CHECK_THAT(query_one(db, "SELECT failure_reason FROM runs"), !Catch::Equals(""));
  }
  // Nothing committed differs from the clean run: what is there is a part of it.
  for (const auto& [key, value] : committed(db, "1")) {
    INFO(key);
    REQUIRE(reference.count(key) == 1);
    CHECK(reference.at(key) == value);
  }
}

// Every call up to `total`, or an even spread of `most` of them (always the first and last).
std::set<long> calls_to_fail(long total, long most = 40) {
  std::set<long> n;
  for (long i = 0; i < std::min(total, most); ++i) n.insert(1 + i * (total - 1) / std::max(1L, std::min(total, most) - 1));
  return n;
}

}  // namespace

TEST_CASE("a failing write, sync or lock at any point leaves a sound database and a clear exit", "[e2e][faults]") {
  TempDir dir("faults");
  write_file(dir.file("run.json"), kRun);
  const Calls calls = count_calls(dir);
  INFO("a clean run makes " << calls.writes << " writes, " << calls.syncs << " syncs, " << calls.locks << " locks");
  REQUIRE(calls.writes > 10);
  const auto reference = committed(dir.file("reference.db"));
  REQUIRE(reference.size() > 20);

  SECTION("disk full from the Nth write on") {
    for (long n : calls_to_fail(calls.writes)) check_outcome(dir, "write:" + std::to_string(n) + ":full", reference);
  }
  SECTION("one I/O error at the Nth write") {
    for (long n : calls_to_fail(calls.writes)) check_outcome(dir, "write:" + std::to_string(n) + ":ioerr", reference);
  }
  SECTION("one I/O error at the Nth sync") {
    for (long n : calls_to_fail(calls.syncs)) check_outcome(dir, "sync:" + std::to_string(n) + ":ioerr", reference);
  }
  SECTION("the Nth lock busy a few times in a row") {
    for (long n : calls_to_fail(calls.locks, 20)) check_outcome(dir, "lock:" + std::to_string(n) + ":busy:3", reference);
  }
}

TEST_CASE("a full disk records the run as failed with the reason when the status still fits", "[e2e][faults]") {
  TempDir dir("fault-reason");
  write_file(dir.file("run.json"), kRun);
  const Calls calls = count_calls(dir);
  // One I/O error in the middle of the run: the flush fails, the status write after it succeeds.
  const std::string db = dir.file("faulted.db");
  const Result r = run_with(dir, db, "write:" + std::to_string(calls.writes / 2) + ":ioerr");
  INFO(r.out);
  REQUIRE(r.exit_code == 3);
  CHECK_THAT(r.out, Catch::Contains("disk I/O error"));
  CHECK(query_one(db, "SELECT status FROM runs") == "failed");
  CHECK_THAT(query_one(db, "SELECT failure_reason FROM runs"), Catch::Contains("disk I/O error"));
  CHECK(query_one(db, "PRAGMA integrity_check") == "ok");
}
