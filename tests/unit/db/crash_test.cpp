// SIGKILL cannot be caught, so nothing marks the run: the file must still be whole, keep every
// committed row, and the run must show up as 'running' with a stale heartbeat.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "db_test_support.hpp"

using namespace siglab::db;
using siglab::db::test::TempDir;

namespace {

constexpr int kKeys = 20;  // points per timestep

// The child: write timestep after timestep as fast as it can, and report each committed
// timestep on the pipe only after flush() returned (so the parent knows what must survive).
[[noreturn]] void write_until_killed(const std::string& path, int fd) {
  try {
    auto db = Database::open(path);
    RunWriter w(db, test::sample_info("crash"));
    for (int64_t t = 1;; ++t) {
      for (int k = 0; k < kKeys; ++k) w.scalar(t, t, "key" + std::to_string(k), double(t * k));
      w.episode(t, t, EpisodeKind::Train, -1.0, 50, false);
      w.flush(t);
      if (::write(fd, &t, sizeof t) != sizeof t) ::_exit(3);
    }
  } catch (...) {
    ::_exit(2);
  }
}

}  // namespace

TEST_CASE("a run killed with SIGKILL mid-write leaves a sound file and a stale running run", "[db]") {
  TempDir tmp;
  const auto path = tmp.file("killed.db");
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::close(fds[0]);
    write_until_killed(path, fds[1]);
  }
  ::close(fds[1]);
  // Let it commit a few hundred batches, then kill it while it is (almost surely) mid-batch.
  int64_t committed = 0;
  while (committed < 300) {
    int64_t t = 0;
    REQUIRE(::read(fds[0], &t, sizeof t) == sizeof t);
    committed = t;
  }
  REQUIRE(::kill(child, SIGKILL) == 0);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGKILL);
  // Timesteps the child committed after its last report still count as committed.
  int64_t t = 0;
  while (::read(fds[0], &t, sizeof t) == sizeof t) committed = t;
  ::close(fds[0]);

  auto db = Database::open(path);
  CHECK(test::text(db, "PRAGMA integrity_check") == "ok");
  CHECK(test::rows(db, "PRAGMA foreign_key_check").empty());
  // Every committed timestep has all its points; at most one more (uncommitted) never appears
  // half-written, because a batch is one transaction.
  const auto last = test::integer(db, "SELECT max(timestep) FROM scalars");
  CHECK(last >= committed);
  CHECK(last <= committed + 1);
  CHECK(test::integer(db, "SELECT count(*) FROM scalars") == last * kKeys);
  CHECK(test::integer(db, "SELECT count(*) FROM episodes") == last);
  CHECK(test::integer(db, "SELECT env_steps FROM runs") == last);

  // Within the default 60 s window it still looks alive ...
  CHECK(test::text(db, "SELECT status FROM run_status") == "running");
  // ... and with a short window it is reported dead; the stored status is untouched.
  db.exec("UPDATE settings SET stale_after_s = 0.05");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  CHECK(test::rows(db, "SELECT status, stored_status, heartbeat_age_s > 0.05 FROM run_status") ==
        std::vector<std::vector<std::string>>{{"stale", "running", "1"}});
}

TEST_CASE("finished and failed runs are never reported stale", "[db]") {
  TempDir tmp;
  auto db = Database::open(tmp.file("s.db"));
  { RunWriter w(db, test::sample_info()); w.finish(RunStatus::Finished, "", 0); }
  { RunWriter w(db, test::sample_info()); w.finish(RunStatus::Failed, "boom", 0); }
  db.exec("UPDATE settings SET stale_after_s = 0");
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  CHECK(test::rows(db, "SELECT status FROM run_status ORDER BY run_id") ==
        std::vector<std::vector<std::string>>{{"finished"}, {"failed"}});
}
