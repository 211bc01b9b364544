// Checkpoint files: what is written reads back, a cut or altered file is refused naming it, a
// checkpoint of another run, build, plugin or config names each difference, and a process killed
// while writing one leaves the previous one whole.
#include <catch2/catch.hpp>

#include "process.hpp"
#include <siglab/run/checkpoint.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

using namespace siglab::run;
using siglab::test::TempDir;

namespace {

Checkpoint sample(int64_t timestep, size_t body_bytes = 1000) {
  Checkpoint c;
  c.identity.run_id = 4;
  c.identity.host_build = "build-a";
  c.identity.config_sha256 = "config-a";
  c.identity.plugins = {{{"kind", "algorithm"}, {"name", "sac"}, {"version", "1.0.0"}, {"sha256", "0123456789abcdef"}}};
  c.timestep = timestep;
  c.env_steps = timestep / 2;
  c.phase = ResumePhase::BeforeEval;
  c.marks = {11, 22, 33, timestep - 5};
  c.body.resize(body_bytes);
  for (size_t i = 0; i < body_bytes; ++i) c.body[i] = uint8_t(i * 7 + timestep);
  return c;
}

}  // namespace

TEST_CASE("a checkpoint reads back as written", "[checkpoint]") {
  TempDir dir("ckpt");
  const std::string path = checkpoint_path(dir.file("x.db"), 4);
  CHECK(path == dir.file("x.db") + "-checkpoints/run-4.ckpt");
  const Checkpoint c = sample(1200);
  write_checkpoint(path, c);
  const Checkpoint r = read_checkpoint(path);
  CHECK(r.timestep == 1200);
  CHECK(r.env_steps == 600);
  CHECK(r.phase == ResumePhase::BeforeEval);
  CHECK((r.marks.event_id == 11 && r.marks.episode_id == 22 && r.marks.timing_rowid == 33 && r.marks.scalars_through == 1195));
  CHECK(r.body == c.body);
  CHECK_NOTHROW(check_identity(path, r.identity, c.identity));
  // Nothing is left beside it: the temporary file was renamed into place.
  CHECK(std::distance(std::filesystem::directory_iterator(dir.file("x.db-checkpoints")), {}) == 1);
}

TEST_CASE("a truncated, altered or foreign file is refused, naming it", "[checkpoint]") {
  TempDir dir("ckpt-bad");
  const std::string path = dir.file("run.ckpt");
  write_checkpoint(path, sample(10));
  const std::string good = siglab::test::read_file(path);
  using Catch::Contains;
  for (size_t cut : {size_t(3), size_t(30), good.size() / 2, good.size() - 1}) {
    siglab::test::write_file(path, good.substr(0, cut));
    CHECK_THROWS_WITH(read_checkpoint(path), Contains(path + ": ") && (Contains("truncated") || Contains("not a siglab")));
  }
  std::string altered = good;
  altered[good.size() - 200] ^= 1;
  siglab::test::write_file(path, altered);
  CHECK_THROWS_WITH(read_checkpoint(path), Contains(path + ": corrupt checkpoint (its SHA-256 does not match"));
  siglab::test::write_file(path, good + "x");
  CHECK_THROWS_WITH(read_checkpoint(path), Contains(path + ": corrupt checkpoint"));
  siglab::test::write_file(path, "SQLite format 3");
  CHECK_THROWS_WITH(read_checkpoint(path), Contains(path + ": not a siglab checkpoint"));
  CHECK_THROWS_WITH(read_checkpoint(dir.file("none.ckpt")), Contains(dir.file("none.ckpt") + ": no checkpoint"));
}

TEST_CASE("a checkpoint of another run, build, plugin or config names every difference", "[checkpoint]") {
  const Checkpoint c = sample(10);
  CheckpointIdentity other = c.identity;
  other.run_id = 5;
  other.config_sha256 = "config-b";
  other.plugins[0]["version"] = "1.1.0";
  CHECK_THROWS_WITH(check_identity("f.ckpt", c.identity, other),
                    Catch::Contains("f.ckpt: checkpoint of another run, build, plugin or config (") &&
                        Catch::Contains("run_id: the checkpoint has 4, this run 5") &&
                        Catch::Contains("resolved config (sha256): the checkpoint has config-a, this run config-b") &&
                        Catch::Contains("plugin 1: the checkpoint has algorithm 'sac' 1.0.0 (sha256 0123456789ab), "
                                        "this run algorithm 'sac' 1.1.0"));
  other = c.identity;
  other.host_build = "build-b";
  CHECK_THROWS_WITH(check_identity("f.ckpt", c.identity, other), Catch::Contains("host build"));
  other = c.identity;
  other.plugins.push_back({{"kind", "generator"}, {"name", "sig"}, {"version", "1.0.0"}, {"sha256", "ff"}});
  CHECK_THROWS_WITH(check_identity("f.ckpt", c.identity, other),
                    Catch::Contains("plugin 2: the checkpoint has no plugin, this run generator 'sig'"));
}

TEST_CASE("SIGKILL while a checkpoint is written leaves the previous one whole", "[checkpoint]") {
  TempDir dir("ckpt-kill");
  const std::string path = dir.file("run.ckpt");
  write_checkpoint(path, sample(1, 1 << 20));
  std::random_device rd;
  for (int round = 0; round < 5; ++round) {
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      for (int64_t t = 2;; ++t) write_checkpoint(path, sample(t, 8 << 20));  // until killed
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(rd() % 150));
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    const Checkpoint r = read_checkpoint(path);  // the old one or a newer one, never a part
    CHECK(r.body == sample(r.timestep, r.body.size()).body);
  }
}
