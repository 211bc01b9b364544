// Monte Carlo returns as rl/mc_returns.hpp defines them, against hand-computed values.
#include <catch2/catch.hpp>

#include <siglab/rl/mc_returns.hpp>

TEST_CASE("a terminal episode: G_T = r_T, then r_t + gamma G_{t+1}", "[mc]") {
  const float r[3] = {-1, -1, 0}, m[3] = {1, 1, 0};
  float g[3];
  siglab::rl::mc_returns(r, m, 3, true, 0.5, g);
  CHECK(g[2] == Approx(0.0));
  CHECK(g[1] == Approx(-1.0));
  CHECK(g[0] == Approx(-1.5));
}

TEST_CASE("a timeout: the last reward continues forever, r_T / (1 - gamma)", "[mc]") {
  const float r[2] = {-1, -1}, m[2] = {1, 1};
  float g[2];
  siglab::rl::mc_returns(r, m, 2, false, 0.9, g);
  CHECK(g[1] == Approx(-10.0));
  CHECK(g[0] == Approx(-1.0 + 0.9 * -10.0));
}

TEST_CASE("an empty episode writes nothing", "[mc]") {
  float g[1] = {7};
  siglab::rl::mc_returns(nullptr, nullptr, 0, true, 0.99, g);
  CHECK(g[0] == 7);
}
