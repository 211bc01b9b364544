// The replay buffer: FIFO after protected demos, MC returns per episode, windows that stop at
// terminals and episode boundaries, and memory close to what its floats cost.
#include <catch2/catch.hpp>

#include "episodes.hpp"

#include <siglab/rl/replay_buffer.hpp>

#include <cmath>
#include <set>

using siglab::rl::BatchStorage;
using siglab::rl::ReplayBuffer;
using siglab::test::add_episode;

TEST_CASE("MC returns are filled when an episode ends and only then", "[replay]") {
  ReplayBuffer b(1, 1, 10);
  const float o = 0, a = 0;
  b.add(&o, &a, -1, &o, 1, false, false);
  BatchStorage s;
  s.resize(1, 1, 1, 1);
  siglab::sdk::Rng rng(1);
  b.sample_into(rng, 1, 1, s, 0);
  CHECK(std::isnan(s.mc_return[0]));  // the episode is still open
  b.add(&o, &a, 0, &o, 0, false, false);
  b.end_episode(true, 0.9);
  std::set<float> seen;
  for (int i = 0; i < 50; ++i) {
    b.sample_into(rng, 1, 1, s, 0);
    seen.insert(s.mc_return[0]);
  }
  CHECK(seen == std::set<float>{-1.0f, 0.0f});
}

TEST_CASE("the ring evicts the oldest online data and never the protected demos", "[replay]") {
  ReplayBuffer b(1, 1, 10);
  add_episode(b, 1, 3, true, /*demo=*/true);
  b.protect_stored();
  for (int e = 2; e < 20; ++e) add_episode(b, e, 3, true);
  CHECK(b.size() == 10);
  CHECK(b.demo_count() == 3);
  BatchStorage s;
  s.resize(400, 1, 1, 1);
  siglab::sdk::Rng rng(2);
  b.sample_into(rng, 400, 1, s, 0);
  std::set<int> episodes;
  int demos = 0;
  for (int i = 0; i < 400; ++i) {
    episodes.insert(int(s.obs[i]) / 100);
    demos += s.is_demo[i];
  }
  CHECK(episodes.count(1) == 1);  // the demo episode survived 18 episodes of eviction
  CHECK(*std::next(episodes.begin()) >= 17);  // of the online data only the newest 7 transitions remain
  CHECK(demos > 0);
  s.resize(50, 1, 1, 1);
  b.sample_demos_into(rng, 50, s, 0);
  for (int i = 0; i < 50; ++i) CHECK(s.is_demo[i] == 1);
}

TEST_CASE("windows of consecutive steps stop at a terminal and never cross episodes", "[replay]") {
  ReplayBuffer b(1, 1, 100);
  add_episode(b, 1, 4, true);
  add_episode(b, 2, 6, false);
  BatchStorage s;
  const uint32_t n = 300, L = 5;
  s.resize(n, L, 1, 1);
  siglab::sdk::Rng rng(3);
  b.sample_into(rng, n, L, s, 0);
  for (uint32_t i = 0; i < n; ++i) {
    const int first = int(s.obs[i * L]);
    const int episode = first / 100;
    for (uint32_t j = 0; j < L; ++j) {
      const size_t row = i * L + j;
      const bool exists = (first % 100) + int(j) < (episode == 1 ? 4 : 6);
      REQUIRE(s.valid[row] == (exists ? 1 : 0));
      if (exists) REQUIRE(int(s.obs[row]) == first + int(j));
    }
  }
}

TEST_CASE("a window stops at the newest stored step", "[replay]") {
  ReplayBuffer b(1, 1, 100);
  const float o = 5, a = 0;
  b.add(&o, &a, -1, &o, 1, false, false);  // one step of an open episode
  BatchStorage s;
  s.resize(1, 3, 1, 1);
  siglab::sdk::Rng rng(4);
  b.sample_into(rng, 1, 3, s, 0);
  CHECK(s.valid[0] == 1);
  CHECK(s.valid[1] == 0);
  CHECK(s.valid[2] == 0);
}

TEST_CASE("a 1M-transition buffer for a 42-dim task costs what its floats cost, within 10%", "[replay][memory]") {
  const size_t capacity = 1000000;
  const uint32_t obs = 42, act = 7;
  ReplayBuffer b(obs, act, capacity);
  // The floats a transition needs: obs, next_obs, action, reward, mask, MC return.
  const double floats_bytes = double(capacity) * (2 * obs + act + 3) * sizeof(float);
  CHECK(double(b.bytes_allocated()) >= floats_bytes);
  CHECK(double(b.bytes_allocated()) / floats_bytes < 1.10);
}

TEST_CASE("sample_distinct_into draws different transitions, all of them when asked for more", "[replay]") {
  ReplayBuffer b(1, 1, 100);
  add_episode(b, 1, 40, false);
  BatchStorage s;
  s.resize(50, 1, 1, 1);
  siglab::sdk::Rng rng(3);
  std::set<float> all;
  for (int round = 0; round < 20; ++round) {
    CHECK(b.sample_distinct_into(rng, 30, s, 0) == 30);
    std::set<float> seen(s.obs.begin(), s.obs.begin() + 30);
    CHECK(seen.size() == 30);  // no repeats within a batch
    all.insert(seen.begin(), seen.end());
  }
  CHECK(all.size() == 40);  // and every transition can be drawn
  CHECK(b.sample_distinct_into(rng, 50, s, 0) == 40);
  CHECK(std::set<float>(s.obs.begin(), s.obs.begin() + 40).size() == 40);
}

TEST_CASE("a saved buffer loads into one that samples exactly as the original", "[replay][checkpoint]") {
  // Wrapped ring after protected demos, and an episode still open: every part of the state.
  ReplayBuffer a(1, 1, 12);
  add_episode(a, 1, 3, true, true);
  a.protect_stored();
  for (int e = 2; e < 6; ++e) add_episode(a, e, 4, e % 2 == 0);
  const float o = 900, act = 0.1f;
  a.add(&o, &act, -1, &o, 1, false, false);  // open
  siglab::nn::ByteWriter w;
  a.save(w);
  const auto bytes = w.take();
  ReplayBuffer b(1, 1, 12);
  siglab::nn::ByteReader r(bytes);
  b.load(r);
  CHECK(r.done());
  CHECK((b.size() == a.size() && b.demo_count() == a.demo_count()));
  // The same draws give the same windows, and the open episode ends the same way in both.
  for (ReplayBuffer* x : {&a, &b}) {
    x->add(&o, &act, -1, &o, 0, false, false);
    x->end_episode(true, 0.9);
  }
  siglab::sdk::Rng ra(3), rb(3);
  BatchStorage sa, sb;
  sa.resize(16, 3, 1, 1);
  sb.resize(16, 3, 1, 1);
  a.sample_into(ra, 16, 3, sa, 0);
  b.sample_into(rb, 16, 3, sb, 0);
  CHECK(sa.obs == sb.obs);
  CHECK(sa.valid == sb.valid);
  CHECK(std::equal(sa.mc_return.begin(), sa.mc_return.end(), sb.mc_return.begin(),
                   [](float x, float y) { return x == y || (std::isnan(x) && std::isnan(y)); }));
  a.sample_demos_into(ra, 4, sa, 0);
  b.sample_demos_into(rb, 4, sb, 0);
  CHECK(sa.obs == sb.obs);

  // Another shape, or a cut state, is refused and leaves the buffer as it was.
  ReplayBuffer other(2, 1, 12);
  siglab::nn::ByteReader r2(bytes);
  CHECK_THROWS_WITH(other.load(r2), Catch::Contains("other dimensions or capacity"));
  const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + bytes.size() / 2);
  ReplayBuffer c(1, 1, 12);
  add_episode(c, 7, 2, true);
  siglab::nn::ByteReader r3(cut);
  CHECK_THROWS(c.load(r3));
  CHECK(c.size() == 2);
}
