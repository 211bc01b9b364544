// Soft target update, gradient-norm clipping, finiteness check.
#include <siglab/nn/param_ops.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace siglab;

TEST_CASE("soft update moves the target by tau towards the source", "[nn][param_ops]") {
  std::vector<float> target{0.0f, 1.0f, 2.0f}, source{10.0f, 10.0f, 10.0f};
  nn::soft_update(target, source, 0.1f);
  CHECK(target[0] == Approx(1.0f));
  CHECK(target[1] == Approx(1.9f));
  CHECK(target[2] == Approx(2.8f));
  nn::soft_update(target, source, 1.0f);
  CHECK(target[1] == 10.0f);
  std::vector<float> other(2);
  CHECK_THROWS(nn::soft_update(target, other, 0.5f));
}

TEST_CASE("clip_grad_norm scales the joint norm like torch", "[nn][param_ops]") {
  std::vector<float> a{3.0f}, b{4.0f};
  const double norm = nn::clip_grad_norm({std::span<float>(a), std::span<float>(b)}, 1.0);
  CHECK(norm == Approx(5.0));
  CHECK(a[0] == Approx(0.6f).epsilon(1e-5));
  CHECK(b[0] == Approx(0.8f).epsilon(1e-5));
  // Under the limit: unchanged.
  std::vector<float> c{0.3f, 0.4f};
  nn::clip_grad_norm({std::span<float>(c)}, 1.0);
  CHECK(c[0] == 0.3f);
  CHECK(nn::grad_norm({std::span<const float>(c)}) == Approx(0.5));
}

TEST_CASE("all_finite spots NaN and Inf", "[nn][param_ops]") {
  std::vector<float> v{1.0f, 2.0f};
  CHECK(nn::all_finite(v));
  v[1] = std::numeric_limits<float>::quiet_NaN();
  CHECK_FALSE(nn::all_finite(v));
  v[1] = std::numeric_limits<float>::infinity();
  CHECK_FALSE(nn::all_finite(v));
}
