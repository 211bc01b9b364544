// The algorithm check (docs/results.md), through the host as a user runs it: on Pendulum,
// SAC and TD3 reach a mean evaluation return above -200 within 15,000 steps for 3 of 3 seeds,
// read back from the database with SQL, and keep it: the median of the last five evaluations
// stays above -400. Runs are stopped at 10,000 timesteps to keep CI short:
// reaching -200 by then satisfies "within 15,000" (measured: by 4-7k, experiments/validation).
#include <catch2/catch.hpp>

#include "host.hpp"
#include "sqlite_rows.hpp"

using namespace siglab::test;

namespace {

void check_pendulum(const std::string& algorithm, int seed) {
  TempDir dir("learn-" + algorithm);
  const std::string db = dir.file("l.db");
  const Result r = run_siglab({"run", kSource + "/experiments/validation/pendulum-" + algorithm + ".json", "--seed",
                               std::to_string(seed), "--db", db, "--quiet", "--set", "trainer.total_timesteps=10000"});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  const std::string first = query_one(db, "SELECT COALESCE(MIN(env_steps), 'never') FROM v_eval WHERE mean_return > -200");
  INFO(algorithm << " seed " << seed << ": first evaluation above -200 at env step " << first);
  REQUIRE(first != "never");
  CHECK(std::stoi(first) <= 15000);
  // Learning, not luck: the median of the last five evaluations (6k-10k) is far above the random
  // policy's -1200 or so. The median, not the last round alone: TD3 on Pendulum swings after it
  // learns (one round at -450 between rounds at -150), and which round swings follows the
  // rounding of the products, so a last-round check flipped with a kernel that changed only that
  // (docs/performance.md). A policy that forgot what it learned fails this for 3 rounds in 5.
  const std::string median_of_last_five =
      query_one(db, "SELECT mean_return FROM (SELECT mean_return FROM v_eval ORDER BY env_steps DESC LIMIT 5) "
                    "ORDER BY mean_return LIMIT 1 OFFSET 2");
  INFO("median of the last five evaluations: " << median_of_last_five);
  CHECK(std::stod(median_of_last_five) > -400);
}

}  // namespace

TEST_CASE("SAC learns Pendulum - seed 1", "[learning][sac]") { check_pendulum("sac", 1); }
TEST_CASE("SAC learns Pendulum - seed 2", "[learning][sac]") { check_pendulum("sac", 2); }
TEST_CASE("SAC learns Pendulum - seed 3", "[learning][sac]") { check_pendulum("sac", 3); }
TEST_CASE("TD3 learns Pendulum - seed 1", "[learning][td3]") { check_pendulum("td3", 1); }
TEST_CASE("TD3 learns Pendulum - seed 2", "[learning][td3]") { check_pendulum("td3", 2); }
TEST_CASE("TD3 learns Pendulum - seed 3", "[learning][td3]") { check_pendulum("td3", 3); }
