// TD3: critic and actor loss gradients by central differences, delayed actor and target updates,
// target policy smoothing bounds, MCAC, determinism, save/load.
#include "algo_test_util.hpp"
#include "critic_grad_check.hpp"
#include "grad_check.hpp"
#include "nn_test_util.hpp"

#include "td3.hpp"

#include <siglab/sdk/plugin.hpp>

#include <catch2/catch.hpp>

#include <cstring>

using namespace siglab;
using algorithms::Td3;
using algorithms::Td3Config;

namespace {
Td3Config small_config() { return test::small_config<Td3Config>(); }
std::vector<float> copy(std::span<const float> s) { return {s.begin(), s.end()}; }
}  // namespace

TEST_CASE("TD3 critic loss gradient matches central differences", "[td3][grad]") {
  Td3 td3(small_config(), 4, 2, 1);
  const test::FakeBatch b(16, 4, 2, 2);
  test::check_critic_gradients(td3, b.view);
}

TEST_CASE("TD3 actor loss gradient matches central differences, no critic weight gradients", "[td3][grad]") {
  Td3 td3(small_config(), 4, 2, 3);
  test::FakeBatch b(16, 4, 2, 4);
  for (int i = 0; i < 2; ++i)
    for (float& g : td3.critic(i).net().grads()) g = 7.0f;
  td3.actor_loss(b.view);
  for (int i = 0; i < 2; ++i)
    for (float g : td3.critic(i).net().grads()) REQUIRE(g == 7.0f);
  nn::Mlp& actor = td3.actor();
  const std::vector<float> g = copy(actor.grads());
  const auto r = test::check_gradient(actor.params(), g, test::mlp_param_indices(actor),
                                      [&] { return td3.actor_loss(b.view); }, {1e-3});
  INFO("checked " << r.checked << " skipped " << r.skipped << " " << r.first_failure);
  CHECK(r.ok());
}

TEST_CASE("TD3 updates the actor and all targets every 2nd update only", "[td3]") {
  Td3 td3(small_config(), 4, 2, 5);
  test::FakeBatch b(16, 4, 2, 6);
  const auto actor0 = copy(td3.actor().params()), tactor0 = copy(td3.target_actor().params());
  const auto tq0 = copy(td3.target_critic(0).net().params()), q0 = copy(td3.critic(0).net().params());
  td3.update(b.view, nullptr, 0);
  CHECK(copy(td3.actor().params()) == actor0);
  CHECK(copy(td3.target_actor().params()) == tactor0);
  CHECK(copy(td3.target_critic(0).net().params()) == tq0);
  CHECK(copy(td3.critic(0).net().params()) != q0);  // critics learn every update
  td3.update(b.view, nullptr, 1);
  CHECK(copy(td3.actor().params()) != actor0);
  CHECK(copy(td3.target_actor().params()) != tactor0);
  CHECK(copy(td3.target_critic(0).net().params()) != tq0);
}

TEST_CASE("TD3 target policy smoothing stays within the clip and the action bounds", "[td3]") {
  Td3 td3(small_config(), 4, 2, 7);
  test::FakeBatch b(16, 4, 2, 8);
  td3.compute_target(b.view);
  // pibar(s') without noise, through act() of a fresh instance with the same seed (same weights).
  Td3 twin(small_config(), 4, 2, 7);
  std::vector<float> pibar(16 * 2);
  twin.act(b.next_obs.data(), 16, true, pibar.data());
  const auto a = td3.next_action();
  bool any_moved = false;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 2; ++i) {
      REQUIRE(std::abs(a(i, j)) <= 1.0f);
      REQUIRE(std::abs(a(i, j) - pibar[j * 2 + i]) <= 0.5f + 1e-6f);
      any_moved |= a(i, j) != pibar[j * 2 + i];
    }
  CHECK(any_moved);
}

TEST_CASE("TD3 MCAC target and exploration noise bounds", "[td3][mcac]") {
  Td3Config mc = small_config();
  mc.mcac = true;
  Td3 a(small_config(), 4, 2, 9), m(mc, 4, 2, 9);
  test::FakeBatch b(16, 4, 2, 10);
  a.compute_target(b.view);
  m.compute_target(b.view);
  for (int i = 0; i < 16; ++i) {
    const float g = b.mc_return[i];
    REQUIRE(m.target()(0, i) == (std::isfinite(g) ? std::max(a.target()(0, i), g) : a.target()(0, i)));
  }
  std::vector<float> act(16 * 2), det(16 * 2);
  a.act(b.obs.data(), 16, false, act.data());
  a.act(b.obs.data(), 16, true, det.data());
  double sq = 0;
  for (std::size_t i = 0; i < act.size(); ++i) {
    REQUIRE(std::abs(act[i]) <= 1.0f);
    sq += (act[i] - det[i]) * (act[i] - det[i]);
  }
  CHECK(std::sqrt(sq / act.size()) == Approx(0.1).epsilon(0.5));  // N(0, 0.1^2), few samples
}

TEST_CASE("TD3 is deterministic given the seed, save/load resumes bit-exactly, NaN raises", "[td3][determinism]") {
  const Td3Config c = small_config();
  Td3 a(c, 4, 2, 31), b(c, 4, 2, 31);
  test::FakeBatch batch(16, 4, 2, 32);
  for (int k = 0; k < 3; ++k) {
    a.update(batch.view, nullptr, k);
    b.update(batch.view, nullptr, k);
  }
  CHECK(a.save_state() == b.save_state());
  Td3 resumed(c, 4, 2, 5);
  resumed.load_state(a.save_state());
  for (int k = 0; k < 3; ++k) {
    a.update(batch.view, nullptr, k);
    resumed.update(batch.view, nullptr, k);
  }
  CHECK(a.save_state() == resumed.save_state());
  batch.next_obs[0] = std::numeric_limits<float>::infinity();
  try {
    a.update(batch.view, nullptr, 9);
    FAIL("no exception");
  } catch (const sdk::Error& e) {
    CHECK(e.status() == SIGLAB_E_NUMERIC);
  }
  // The schema is the one source of the defaults (Td3Config holds none): they are TD3's paper
  // values, restated here so that a changed default is a failing test, not a silent change.
  const Td3Config d = Td3Config::defaults();
  CHECK(d.policy_noise == 0.2f);
  CHECK(d.noise_clip == 0.5f);
  CHECK(d.exploration_noise == 0.1f);
  CHECK(d.policy_delay == 2);
  CHECK(d.hidden == std::vector<int>{256, 256});
  CHECK_THROWS_AS(Td3Config::from_json(nlohmann::json{{"policy_delay", 0}}), sdk::Error);
}
