// Adam against a sequence computed by hand from the update rule (lr 0.1, defaults otherwise).
#include <siglab/nn/adam.hpp>

#include <catch2/catch.hpp>

using namespace siglab;

TEST_CASE("Adam follows the hand-computed sequence", "[nn][adam]") {
  // p0 = 1, grads 0.5, -1, 2, 0:
  //  t=1: m = 0.05,    v = 0.00025,     m^ = 0.5,     v^ = 0.25         -> p = 1 - 0.1 = 0.9
  //  t=2: m = -0.055,  v = 0.00124975,  m^ = -0.28947, v^ = 0.625188    -> p = 0.9366104
  //  t=3: m = 0.1505,  v = 0.0052485,   m^ = 0.55678, v^ = 1.750943     -> p = 0.8946448
  //  t=4: m = 0.13545, v = 0.00524325 (g = 0 still moves p by momentum) -> p = 0.8602692
  nn::Adam adam(1, nn::AdamOptions{0.1f});
  std::vector<float> p{1.0f}, g{0.0f};
  const double grads[] = {0.5, -1.0, 2.0, 0.0};
  const double expect[] = {0.900000002, 0.9366103542405654, 0.8946447927181046, 0.8602691582840684};
  for (int t = 0; t < 4; ++t) {
    g[0] = static_cast<float>(grads[t]);
    adam.step(p, g);
    INFO("step " << t + 1);
    CHECK(p[0] == Approx(expect[t]).margin(2e-6));
  }
  CHECK(adam.steps() == 4);
  CHECK(adam.first_moment()[0] == Approx(0.13545).margin(1e-6));
  // float beta2 = 0.999f carries a 1.3e-5 relative error into v.
  CHECK(adam.second_moment()[0] == Approx(0.00524325175).epsilon(1e-4));
}

TEST_CASE("Adam first step moves each parameter by lr against its gradient's sign", "[nn][adam]") {
  nn::Adam adam(3, nn::AdamOptions{0.01f});
  std::vector<float> p{0.0f, 1.0f, -2.0f}, g{3.0f, -1e-3f, 0.0f};
  adam.step(p, g);
  CHECK(p[0] == Approx(-0.01f));
  CHECK(p[1] == Approx(1.01f));
  CHECK(p[2] == -2.0f);  // zero gradient, zero moments: no move
}

TEST_CASE("Adam rejects a size mismatch", "[nn][adam]") {
  nn::Adam adam(2, {});
  std::vector<float> p(3), g(3);
  CHECK_THROWS(adam.step(p, g));
}
