// MCAC in all five algorithms through the one shared target helper: from the same seed, the
// MCAC target is max(TD target, G_t) on real and demo transitions, and the TD target itself on
// imagined ones (they carry no Monte Carlo return).
#include "algo_test_util.hpp"
#include "window_batch.hpp"

#include "cql.hpp"
#include "gqe.hpp"
#include "oefd.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace siglab;
using namespace siglab::algorithms;

namespace {

// Rows of a FakeBatch: imagined where G is NaN (as the buffer stores them), demo on every 4th.
void flag_rows(test::FakeBatch& b) {
  for (std::size_t i = 0; i < b.mc_return.size(); ++i) {
    b.is_imagined[i] = std::isnan(b.mc_return[i]);
    b.is_demo[i] = !b.is_imagined[i] && i % 4 == 0;
  }
  b.refresh();
}

template <class A, class Config>
void check_mcac(Config plain, Config mcac, const siglab_batch& batch, uint32_t stride) {
  A a(plain, 3, 2, 31), m(mcac, 3, 2, 31);  // same seed: same networks and noise
  a.compute_target(batch);
  m.compute_target(batch);
  int bounded = 0, imagined = 0, demo = 0;
  for (uint32_t i = 0; i < batch.n; ++i) {
    const float y = a.target()(0, i), y_mcac = m.target()(0, i), g = batch.mc_return[i * stride];
    if (batch.is_imagined[i * stride]) {
      ++imagined;
      CHECK(std::isnan(g));
      CHECK(y_mcac == y);
    } else {
      demo += batch.is_demo[i * stride];
      REQUIRE(std::isfinite(g));
      CHECK(y_mcac == std::max(y, g));
      bounded += g > y;
    }
  }
  INFO(A::name << ": bounded " << bounded << ", imagined " << imagined << ", demo " << demo);
  CHECK(bounded > 0);
  CHECK(imagined > 0);
  CHECK(demo > 0);
}

template <class Config>
Config with_mcac(Config c, bool on) {
  if constexpr (requires { c.sac; }) c.sac.mcac = on;
  else if constexpr (requires { c.td3; }) c.td3.mcac = on;
  else c.mcac = on;
  return c;
}

}  // namespace

TEST_CASE("MCAC bounds real and demo targets by G_t and leaves imagined ones, in all five", "[mcac]") {
  test::FakeBatch b(64, 3, 2, 30);
  flag_rows(b);
  SacConfig sac = SacConfig::defaults();
  sac.hidden = {16, 16};
  Td3Config td3 = Td3Config::defaults();
  td3.hidden = {16, 16};
  OefdConfig oefd = OefdConfig::defaults();
  oefd.td3.hidden = {16, 16};
  CqlConfig cql = CqlConfig::defaults();
  cql.sac.hidden = {16, 16};
  check_mcac<Sac>(with_mcac(sac, false), with_mcac(sac, true), b.view, 1);
  check_mcac<Td3>(with_mcac(td3, false), with_mcac(td3, true), b.view, 1);
  check_mcac<Oefd>(with_mcac(oefd, false), with_mcac(oefd, true), b.view, 1);
  check_mcac<Cql>(with_mcac(cql, false), with_mcac(cql, true), b.view, 1);

  // GQE on windows from a buffer holding demo, real and imagined episodes: the first step's G.
  GqeConfig gqe = GqeConfig::defaults();
  gqe.sac.hidden = {16, 16};
  gqe.n = 4;
  test::WindowBatch w(128, 4, 3, 2, 32);
  check_mcac<Gqe>(with_mcac(gqe, false), with_mcac(gqe, true), w.view, 4);
}
