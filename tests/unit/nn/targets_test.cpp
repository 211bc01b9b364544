// rl/targets.hpp on its own: TD target, terminal masks, the MCAC lower bound and NaN returns.
#include <siglab/rl/targets.hpp>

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

TEST_CASE("MCAC: y = max(y, G) where G is finite, NaN keeps the TD target", "[rl][targets]") {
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

// GQE's lambda-return over windows (seq_len steps per sample, [sample][step] layout).
namespace {

struct Window {
  std::vector<float> r, mask, v, G;
  std::vector<uint8_t> valid;
};

float lambda_target(const Window& w, std::size_t seq_len, float gamma, float lambda, bool mcac = false) {
  std::vector<float> y(w.r.size() / seq_len);
  rl::lambda_return_target(w.r, w.mask, w.valid, w.v, mcac ? std::span<const float>(w.G) : std::span<const float>{},
                           seq_len, {gamma, lambda, mcac}, y);
  return y[0];
}

}  // namespace

TEST_CASE("lambda-return: a full window against a hand computation", "[rl][targets][gqe]") {
  // gamma 0.9, lambda 0.5, rewards 1 2 3, next values 10 20 30, no terminal:
  //   G1 = 1 + 0.9*10 = 10, G2 = 1 + 0.9*2 + 0.81*20 = 19, G3 = 1 + 1.8 + 0.81*3 + 0.729*30 = 27.1
  //   w = (0.5, 0.25, 0.125) / 0.875 = (4, 2, 1) / 7  ->  y = (40 + 38 + 27.1) / 7
  const Window w{{1, 2, 3}, {1, 1, 1}, {10, 20, 30}, {}, {1, 1, 1}};
  CHECK(lambda_target(w, 3, 0.9f, 0.5f) == Approx(105.1 / 7.0).epsilon(1e-6));
}

TEST_CASE("lambda-return: a terminal truncates the window and drops its bootstrap", "[rl][targets][gqe]") {
  // Terminal at step 2: G1 = 10, G2 = 1 + 0.9*2 = 2.8 (no value after it); weights renormalised
  // over two steps: (0.5, 0.25) / 0.75 = (2/3, 1/3).
  const Window w{{1, 2, 0}, {1, 0, 0}, {10, 20, 0}, {}, {1, 1, 0}};
  CHECK(lambda_target(w, 3, 0.9f, 0.5f) == Approx((2 * 10.0 + 2.8) / 3.0).epsilon(1e-6));
  // A terminal inside a window the buffer marked valid further on still ends it.
  const Window on{{1, 2, 3}, {1, 0, 1}, {10, 20, 30}, {}, {1, 1, 1}};
  CHECK(lambda_target(on, 3, 0.9f, 0.5f) == Approx((2 * 10.0 + 2.8) / 3.0).epsilon(1e-6));
}

TEST_CASE("lambda-return: a window cut by its episode's end (a timeout) bootstraps its last step", "[rl][targets][gqe]") {
  // Step 3 belongs to another episode (invalid); step 2 was a timeout (mask 1): G2 = 19 as above.
  const Window w{{1, 2, 0}, {1, 1, 0}, {10, 20, 0}, {}, {1, 1, 0}};
  CHECK(lambda_target(w, 3, 0.9f, 0.5f) == Approx((2 * 10.0 + 19.0) / 3.0).epsilon(1e-6));
}

TEST_CASE("lambda-return: lambda 0 is the one-step target, lambda 1 the mean of the h-step returns", "[rl][targets][gqe]") {
  const Window w{{1, 2, 3}, {1, 1, 1}, {10, 20, 30}, {}, {1, 1, 1}};
  CHECK(lambda_target(w, 3, 0.9f, 0.0f) == Approx(10.0).epsilon(1e-6));
  CHECK(lambda_target(w, 3, 0.9f, 1.0f) == Approx((10.0 + 19.0 + 27.1) / 3.0).epsilon(1e-6));
}

TEST_CASE("lambda-return with MCAC: the first step's G bounds the target, NaN (imagined) keeps it", "[rl][targets][gqe][mcac]") {
  Window w{{1, 2, 3, 1, 2, 3}, {1, 1, 1, 1, 1, 1}, {10, 20, 30, 10, 20, 30}, {100, -1, -1, kNaN, 100, 100}, {1, 1, 1, 1, 1, 1}};
  std::vector<float> y(2);
  rl::lambda_return_target(w.r, w.mask, w.valid, w.v, w.G, 3, {0.9f, 0.5f, true}, y);
  CHECK(y[0] == 100.0f);                                // G of the first step above: it wins
  CHECK(y[1] == Approx(105.1 / 7.0).epsilon(1e-6));     // unknown G: the lambda-return alone
}

TEST_CASE("lambda-return refuses bad shapes and windows without a first step", "[rl][targets][gqe]") {
  const Window w{{1, 2}, {1, 1}, {10, 20}, {}, {0, 0}};
  std::vector<float> y(1);
  CHECK_THROWS(rl::lambda_return_target(w.r, w.mask, w.valid, w.v, {}, 2, {}, y));
  CHECK_THROWS(rl::lambda_return_target(w.r, w.mask, w.valid, w.v, {}, 3, {}, y));
  CHECK_THROWS(rl::lambda_return_target(w.r, w.mask, w.valid, w.v, {}, 2, {0.9f, 0.5f, true}, y));  // no G
}
