// Golden scalars of SSG (tests/support/golden.hpp): at a fixed seed, a few updates of SIM, AVM
// and RIM (both RIM kinds) on a fixed synthetic batch; the losses of every update and the
// predictions of the trained models at four fixed inputs. The pinned values change only when
// SSG's math changes on purpose.
#include "golden.hpp"

#include "ssg.hpp"

#include <siglab/rl/replay_buffer.hpp>
#include <siglab/sdk/random.hpp>

#include <catch2/catch.hpp>

using namespace siglab;

namespace {

constexpr int kObs = 4, kAct = 2, kN = 64, kUpdates = 5;

// The fixed synthetic batch (SSG reads its obs, act, reward and next_obs).
rl::BatchStorage transitions() {
  rl::BatchStorage t;
  t.resize(kN, 1, kObs, kAct);
  sdk::Rng rng(17);
  for (float& x : t.obs) x = float(rng.normal(0.2, 1.5));
  for (float& x : t.act) x = float(rng.uniform(-0.9, 0.9));
  for (float& x : t.reward) x = rng.uniform() < 0.3 ? 0.0f : -1.0f;
  for (size_t i = 0; i < t.next_obs.size(); ++i) t.next_obs[i] = t.obs[i] + float(rng.normal(0.0, 0.1));
  return t;
}

std::vector<std::pair<std::string, double>> run(sig::RimKind rim) {
  sig::SsgOptions o;
  o.hidden = {32, 32};
  o.rim = rim;
  o.reward_levels = {-1.0f, 0.0f};
  sdk::Rng rng(3);
  sig::Ssg ssg(o, kObs, kAct, rng);
  const rl::BatchStorage t = transitions();
  double l_s = 0, l_a = 0, l_r = 0, objective = 0;
  for (int k = 0; k < kUpdates; ++k) {
    const sig::SsgLosses L = ssg.update(t.view());
    l_s += L.l_s;
    l_a += L.l_a;
    l_r += L.l_r;
    objective += L.rim_objective;
  }
  std::vector<float> next(4 * kObs), reward(4 * size_t(ssg.reward_outputs()));
  ssg.predict_next(t.obs.data(), t.act.data(), 4, next.data());
  ssg.predict_reward(t.next_obs.data(), 4, reward.data());
  double next_sum = 0, reward_sum = 0;
  for (float v : next) next_sum += v;
  for (size_t i = 0; i < reward.size(); ++i) reward_sum += double(i % 3 + 1) * reward[i];
  return {{"sum l_s", l_s}, {"sum l_a", l_a}, {"sum l_r", l_r}, {"sum rim objective", objective},
          {"probe next sum", next_sum}, {"probe reward sum", reward_sum}};
}

}  // namespace

TEST_CASE("golden scalars: SSG with the L1 RIM", "[golden][ssg]") {
  test::check_golden(run(sig::RimKind::l1), {
      {"sum l_s", 0.938630506},
      {"sum l_a", 3.80047933},
      {"sum l_r", 3.41583378},
      {"sum rim objective", 3.41583378},
      {"probe next sum", -2.89079636},
      {"probe reward sum", -0.241311572},
  });
}

TEST_CASE("golden scalars: SSG with the reward-level RIM", "[golden][ssg]") {
  test::check_golden(run(sig::RimKind::levels), {
      {"sum l_s", 0.938630506},
      {"sum l_a", 3.80047933},
      {"sum l_r", 3.375},
      {"sum rim objective", 3.43490036},
      {"probe next sum", -2.89079636},
      {"probe reward sum", 7.52918312},
  });
}
