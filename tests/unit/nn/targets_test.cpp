// rl/targets.hpp on its own: TD target, terminal masks, the MCAC lower bound and NaN returns.
#include "rl/targets.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <vector>

using namespace siglab;

namespace {
const float kNaN = std::numeric_limits<float>::quiet_NaN();
}

TEST_CASE("critic_target: r + gamma mask v", "[rl][targets]") {
  const std::vector<float> r{1.0f, -1.0f, 0.5f}, mask{1.0f, 0.0f, 1.0f}, v{10.0f, 10.0f, -2.0f};
  std::vector<float> y(3);
  rl::critic_target(r, mask, v, {}, {0.9f, false}, y);
  CHECK(y[0] == Approx(1.0f + 0.9f * 10.0f));
  CHECK(y[1] == -1.0f);  // terminal: no bootstrap
  CHECK(y[2] == Approx(0.5f - 1.8f));
}

TEST_CASE("MCAC: y = max(y, G) where G is finite; NaN keeps the TD target", "[rl][targets]") {
  const std::vector<float> r{0.0f, 0.0f, 0.0f, 0.0f}, mask{1.0f, 1.0f, 1.0f, 0.0f}, v{1.0f, 1.0f, 1.0f, 1.0f};
  const std::vector<float> G{5.0f, -5.0f, kNaN, 3.0f};
  std::vector<float> y(4);
  rl::critic_target(r, mask, v, G, {0.99f, true}, y);
  CHECK(y[0] == 5.0f);            // G above the TD target
  CHECK(y[1] == Approx(0.99f));   // G below: TD target
  CHECK(y[2] == Approx(0.99f));   // imagined (NaN): TD target
  CHECK(y[3] == 3.0f);            // terminal TD target 0, G = 3
  // Without MCAC the returns are ignored (and may be absent).
  rl::critic_target(r, mask, v, G, {0.99f, false}, y);
  CHECK(y[0] == Approx(0.99f));
  CHECK(y[3] == 0.0f);
}

TEST_CASE("MCAC with infinite returns: only finite G bound the target", "[rl][targets]") {
  std::vector<float> y{1.0f, 1.0f};
  const std::vector<float> G{std::numeric_limits<float>::infinity(), 2.0f};
  rl::apply_mc_lower_bound(y, G);
  CHECK(y[0] == 1.0f);
  CHECK(y[1] == 2.0f);
}

TEST_CASE("critic_target refuses mismatched lengths", "[rl][targets]") {
  const std::vector<float> r(3), mask(3), v(2);
  std::vector<float> y(3);
  CHECK_THROWS(rl::critic_target(r, mask, v, {}, {}, y));
  const std::vector<float> v3(3);
  CHECK_THROWS(rl::critic_target(r, mask, v3, {}, {0.99f, true}, y));  // MCAC without returns
}
