// siglab sweep run: local workers, a cell that fails mid-run, cells that cannot start, a worker
// killed with SIGKILL, and reruns that skip what finished and retry what did not (or, with
// --skip-failed, leave alone what failed in its own run).
#include <catch2/catch.hpp>

#include "sqlite_rows.hpp"
#include "sweep_support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <future>
#include <thread>

using namespace siglab::test;
namespace fs = std::filesystem;

namespace {

std::string cell_db(const TempDir& dir, const std::string& key) { return dir.file("cells/cells/" + key + ".db"); }

// The pid of the process whose command line has `arg` as one argument, or -1.
pid_t find_process_with_arg(const std::string& arg) {
  // Processes come and go while we look: error codes, not exceptions.
  std::error_code ec;
  for (auto it = fs::directory_iterator("/proc", ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const auto& entry = *it;
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string cmdline = read_file(entry.path().string() + "/cmdline");
    size_t at = 0;
    while (at < cmdline.size()) {
      const size_t end = cmdline.find('\0', at);
      if (cmdline.compare(at, (end == std::string::npos ? cmdline.size() : end) - at, arg) == 0)
        return std::stoi(name);
      if (end == std::string::npos) break;
      at = end + 1;
    }
  }
  return -1;
}

}  // namespace

TEST_CASE("a local sweep survives failing cells, and reruns skip the finished ones", "[e2e][sweep]") {
  TempDir dir("sweep-local");
  // 6 cells: random (finishes), failing that never fails (fail_at beyond the run), failing at t=1500.
  const auto sweep = write_sweep(dir, {{"algorithm", {"random", {{"name", "failing"}, {"config", {{"fail_at", 1000000}}}},
                                                      {{"name", "failing"}, {"config", {{"fail_at", 1500}}}}}},
                                       {"seed", {1, 2}}});
  const std::vector<std::string> base = {"sweep", "run", sweep, "--jobs", "2", "--db-dir", dir.file("cells")};
  auto with = [&](std::vector<std::string> extra) {
    auto args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return run_siglab(args);
  };

  // 1. Without the fixture plugins the four `failing` cells cannot even start: the sweep goes on.
  const auto first = with({});
  CHECK(first.exit_code == 1);
  CHECK_THAT(first.out, Catch::Contains("6 cells: 2 finished now, 0 skipped (finished before), 4 failed"));
  CHECK_THAT(first.out, Catch::Contains("taken by this sweep's workers"));
  CHECK_THAT(first.out, Catch::Contains("failed: cell 2 (algorithm={") && Catch::Contains("failing") &&
                            Catch::Contains("(exit 2)"));
  const auto keys = manifest_keys(dir.file("cells/manifest.jsonl"));
  REQUIRE(keys.size() == 6);
  CHECK(query(cell_db(dir, keys[0]), "SELECT status, run_key FROM runs") == Rows{{"finished", keys[0]}});
  CHECK_FALSE(fs::exists(cell_db(dir, keys[2])));  // refused before a database was opened

  // 2. With them: the two finished cells are skipped; fail_at 1000000 now finishes; fail_at 1500
  //    fails mid-run, with the plugin's reason recorded in its file and reported.
  const auto second = with({"--plugin-dir", kFailingPlugins});
  CHECK(second.exit_code == 1);
  CHECK_THAT(second.out, Catch::Contains("6 cells: 2 finished now, 2 skipped (finished before), 2 failed"));
  CHECK_THAT(second.out, Catch::Contains("loss diverged (fixture) at t=1500") && Catch::Contains("(exit 1)"));
  CHECK(query(cell_db(dir, keys[0]), "SELECT count(*) FROM runs") == Rows{{"1"}});  // not run again
  CHECK(query(cell_db(dir, keys[2]), "SELECT status FROM runs") == Rows{{"finished"}});
  CHECK(query(cell_db(dir, keys[4]), "SELECT status, failure_reason LIKE '%diverged%' FROM runs") ==
        Rows{{"failed", "1"}});

  // 3. Again, merging: only the two failing cells run (a second attempt each, kept beside the first).
  const auto third = with({"--plugin-dir", kFailingPlugins, "--merge", dir.file("all.db")});
  CHECK(third.exit_code == 1);
  CHECK_THAT(third.out, Catch::Contains("6 cells: 0 finished now, 4 skipped (finished before), 2 failed"));
  CHECK(query(cell_db(dir, keys[5]), "SELECT count(*), group_concat(status) FROM runs") == Rows{{"2", "failed,failed"}});
  CHECK_THAT(third.out, Catch::Contains("8 run(s) added") && Catch::Contains("integrity and foreign keys ok"));
  CHECK(query(dir.file("all.db"), "SELECT status, count(*), count(DISTINCT run_key) FROM runs GROUP BY status "
                                  "ORDER BY status") == Rows{{"failed", "4", "2"}, {"finished", "4", "4"}});

  // 4. --skip-failed: the two cells that failed in their own runs are left alone (no third
  //    attempt), and the sweep still says it did not succeed.
  const auto fourth = with({"--plugin-dir", kFailingPlugins, "--skip-failed"});
  CHECK(fourth.exit_code == 1);
  CHECK_THAT(fourth.out, Catch::Contains("6 cells: 0 finished now, 4 skipped (finished before), 2 skipped (failed "
                                         "before), 0 failed"));
  CHECK_THAT(fourth.out, Catch::Contains("without --skip-failed a rerun retries the 2 cell(s)"));
  CHECK(query_one(cell_db(dir, keys[5]), "SELECT count(*) FROM runs") == "2");
}

TEST_CASE("a worker killed with SIGKILL fails its cell with the signal, the others finish", "[e2e][sweep]") {
  TempDir dir("sweep-kill");
  const auto sweep = write_sweep(dir, {{"trainer.total_timesteps", {2000, 100000000}}, {"seed", {1}}});
  auto sweep_run = std::async(std::launch::async, [&] {
    return run_siglab({"sweep", "run", sweep, "--jobs", "2", "--db-dir", dir.file("cells")});
  });
  // Cell 1 runs "forever": wait until it has committed rows, then kill its worker.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::string long_db;
  pid_t worker = -1;
  while (std::chrono::steady_clock::now() < deadline) {
    if (long_db.empty() && fs::exists(dir.file("cells/manifest.jsonl"))) {
      const auto keys = manifest_keys(dir.file("cells/manifest.jsonl"));
      if (keys.size() == 2) long_db = cell_db(dir, keys[1]);
    }
    if (!long_db.empty() && fs::exists(long_db)) {
      try {
        if (std::stoi(query_one(long_db, "SELECT count(*) FROM scalar_points")) > 0) worker = find_process_with_arg(long_db);
      } catch (const std::exception&) {
        // schema not there yet
      }
    }
    if (worker > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  REQUIRE(worker > 0);
  REQUIRE(kill(worker, SIGKILL) == 0);
  const auto r = sweep_run.get();
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains("1 finished now") && Catch::Contains("1 failed"));
  CHECK_THAT(r.out, Catch::Contains("failed: cell 1") && Catch::Contains("killed by signal 9"));
  // The file tells the truth on its own: the run row is closed as failed, with the signal.
  CHECK(query(long_db, "SELECT status, failure_reason FROM runs") ==
        Rows{{"failed", "worker killed by signal 9 (Killed)"}});
  CHECK(query_one(long_db, "PRAGMA integrity_check") == "ok");
}

TEST_CASE("a stopped or killed sweep interrupts its workers, and they record it", "[e2e][sweep]") {
  // SIGINT: the sweep stops its workers and exits 130. SIGKILL: the workers learn it from the
  // kernel (parent-death signal) and still close their runs, so nothing runs on unseen.
  int sig = SIGINT;
  SECTION("SIGINT") { sig = SIGINT; }
  SECTION("SIGKILL") { sig = SIGKILL; }
  TempDir dir("sweep-int");
  const auto sweep = write_sweep(dir, {{"seed", {1, 2, 3}}}, 100000000);
  const std::string out = dir.file("sweep.out");
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    execl(kHost.c_str(), kHost.c_str(), "sweep", "run", sweep.c_str(), "--jobs", "2", "--db-dir",
          dir.file("cells").c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Both workers have committed rows: the sweep is in full swing.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  size_t writing = 0;
  while (writing < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    writing = 0;
    if (!fs::exists(dir.file("cells/manifest.jsonl"))) continue;
    for (const auto& k : manifest_keys(dir.file("cells/manifest.jsonl"))) {
      try {
        if (fs::exists(cell_db(dir, k)) && query_one(cell_db(dir, k), "SELECT count(*) FROM scalar_points") != "0")
          ++writing;
      } catch (const std::exception&) {
      }
    }
  }
  REQUIRE(writing == 2);
  REQUIRE(kill(pid, sig) == 0);
  int status = 0;
  waitpid(pid, &status, 0);
  INFO(read_file(out));
  if (sig == SIGINT) {
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    CHECK_THAT(read_file(out), Catch::Contains("0 failed, interrupted (rerun to continue)"));
  } else {
    CHECK(WIFSIGNALED(status));
  }
  // The two that ran say so (a killed sweep's workers may need a moment); the third never
  // started. None counts as finished for a rerun.
  const auto keys = manifest_keys(dir.file("cells/manifest.jsonl"));
  auto interrupted = [&] {
    size_t n = 0;
    for (const auto& k : keys) {
      try {
        if (fs::exists(cell_db(dir, k)) &&
            query(cell_db(dir, k), "SELECT status, failure_reason LIKE 'interrupted by SIGTERM%' FROM runs") ==
                Rows{{"interrupted", "1"}})
          ++n;
      } catch (const std::exception&) {
        // busy: a worker is closing its file right now (the helper has no busy timeout)
      }
    }
    return n;
  };
  for (int i = 0; i < 200 && interrupted() < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  CHECK(interrupted() == 2);
  // No worker left behind: a worker that has recorded its run may still be exiting, so wait a while.
  for (int i = 0; i < 200 && find_process_with_arg(dir.file("cells/manifest.jsonl")) != -1; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  CHECK(find_process_with_arg(dir.file("cells/manifest.jsonl")) == -1);
}
