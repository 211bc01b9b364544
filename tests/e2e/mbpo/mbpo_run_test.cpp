// A short SAC + MBPO run on Navigation as a user runs it: the ensemble retrains every train_every
// timesteps, rollouts fill the imagined buffer up to the capacity MBPO asks for, policy batches
// are 1 - real_ratio imagined, the host runs updates_per_step updates, and the disagreement per
// rollout step is in the database. (Killed and resumed: tests/e2e/resume_test.cpp.)
#include <catch2/catch.hpp>

#include "host.hpp"
#include "sqlite_rows.hpp"

#include <cmath>
#include <string>

using namespace siglab::test;

namespace {

// A small ensemble and few rollouts keep it to seconds. The schedule [0, 2, 1, 3] over epochs of
// 500 env steps: length 1 in epoch 0, 2 in epoch 1, 3 from epoch 2 on.
const char* kMbpoRun = R"({
  "experiment": "e2e-mbpo", "seed": 3,
  "env": {"name": "navigation"},
  "algorithm": {"name": "sac", "config": {"hidden": [32, 32], "batch_size": 64}},
  "generator": {"name": "mbpo", "config": {"members": 3, "elites": 2, "hidden": [32, 32],
                                            "weight_decay": [0.00005, 0.0001, 0.0001], "train_every": 250,
                                            "max_epochs": 5, "rollouts_per_step": 2, "rollout_schedule": [0, 2, 1, 3],
                                            "epoch_length": 500, "real_ratio": 0.25, "updates_per_step": 3}},
  "trainer": {"total_timesteps": 1500, "random_steps": 200, "learning_starts": 200, "eval_every": 500,
              "eval_episodes": 2, "log_every": 250}
})";

}  // namespace

TEST_CASE("SAC + MBPO on Navigation: retrains, rollouts, imagined share and disagreement in the database", "[e2e][mbpo]") {
  TempDir dir("mbpo_run");
  const std::string db = dir.file("mbpo.db");
  const Result r = run_siglab({"run", write_config(dir, kMbpoRun), "--db", db, "--quiet"});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  REQUIRE(query_one(db, "SELECT status FROM runs") == "finished");
  CHECK(query_one(db, "SELECT generator FROM runs") == "mbpo");
  // MBPO never cuts interaction: every timestep is an env step, and no switch event.
  CHECK(query_one(db, "SELECT env_steps FROM runs") == "1500");
  CHECK(query_one(db, "SELECT count(*) FROM events WHERE kind = 'switch'") == "0");

  // Retrains at the first policy update (t = 200) and every 250 timesteps after: 250, 500, ..., 1500.
  CHECK(query_one(db, "SELECT count(*) FROM scalars WHERE key = 'mbpo/holdout_mse'") == "6");
  CHECK(std::stod(query_one(db, "SELECT max(value) FROM scalars WHERE key = 'mbpo/epochs'")) <= 5);
  // Each rollout: 2 x 250 start states; the length follows the schedule by env-step epoch.
  const Rows lengths = query(db, "SELECT timestep, value FROM scalars WHERE key = 'mbpo/rollout_length' ORDER BY timestep");
  REQUIRE(lengths.size() == 6);
  CHECK(lengths.front()[1] == "1.0");
  CHECK(lengths.back()[1] == "3.0");
  // Disagreement at each rollout step that was reached, and its mean.
  CHECK(query_one(db, "SELECT count(*) FROM scalars WHERE key = 'mbpo/disagreement'") == "6");
  CHECK(query_one(db, "SELECT count(*) FROM scalars WHERE key = 'mbpo/disagreement/h01'") == "6");
  CHECK(query_one(db, "SELECT count(*) FROM scalars WHERE key = 'mbpo/disagreement/h03'") != "0");
  CHECK(std::stod(query_one(db, "SELECT min(value) FROM scalars WHERE key = 'mbpo/disagreement'")) > 0);

  // The host followed the advice: 3 updates per timestep, the imagined buffer's capacity
  // retain_epochs x rollouts_per_step x epoch_length x length = 1000 x length, and 75% of each
  // policy batch imagined once rollouts exist.
  CHECK(query_one(db, "SELECT min(value) || ' ' || max(value) FROM scalars WHERE key = 'generator/updates_per_step'") ==
        "3.0 3.0");
  CHECK(query_one(db, "SELECT value FROM scalars WHERE key = 'buffer/imagined_capacity' ORDER BY timestep DESC LIMIT 1") ==
        "3000.0");
  const double imagined = std::stod(query_one(db, "SELECT value FROM scalars WHERE key = 'buffer/imagined' ORDER BY timestep DESC LIMIT 1"));
  CHECK(imagined > 0);
  CHECK(imagined <= 3000);
  const double share = std::stod(query_one(
      db, "SELECT value FROM scalars WHERE key = 'batch/imagined_fraction' ORDER BY timestep DESC LIMIT 1"));
  CHECK(share == Approx(0.75).margin(0.02));
}
