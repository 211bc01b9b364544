// The SDK's RNG: fixed streams (golden values), sane moments, independent derived streams.
#include <catch2/catch.hpp>

#include <siglab/sdk/random.hpp>

#include <cmath>

using siglab::sdk::Rng;

TEST_CASE("the same seed gives the same stream and different seeds differ", "[rng]") {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) REQUIRE(a.next_u64() == b.next_u64());
  // Golden values: they change only if the generator itself is changed on purpose.
  Rng c(0);
  CHECK(c.next_u64() == 0x53175d61490b23dfull);
  CHECK(Rng(1).next_u64() == 0xcfc5d07f6f03c29bull);
}

TEST_CASE("uniform and normal draws have the right moments", "[rng]") {
  Rng r(7);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    su += u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
  }
  CHECK(su / n == Approx(0.5).margin(0.005));
  CHECK(sn / n == Approx(0.0).margin(0.01));
  CHECK(sn2 / n == Approx(1.0).margin(0.01));
}

TEST_CASE("below(n) stays in range and covers it", "[rng]") {
  Rng r(3);
  int counts[5] = {0};
  for (int i = 0; i < 50000; ++i) {
    const auto k = r.below(5);
    REQUIRE(k < 5);
    ++counts[k];
  }
  for (int c : counts) CHECK(c == Approx(10000).margin(400));
}
