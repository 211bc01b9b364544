// The replay buffer read in insertion order (a generator's holdout of recent data, ABI 1.3) and
// resized keeping its newest transitions (a generator's imagined_capacity): the order, the
// episodes and their windows, the open episode and the protected demonstrations survive.
#include <catch2/catch.hpp>

#include "episodes.hpp"

#include <siglab/rl/replay_buffer.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

using siglab::rl::BatchStorage;
using siglab::rl::ReplayBuffer;
using siglab::test::add_episode;

namespace {

// The observations of every stored transition, oldest first (read_into over the whole buffer).
std::vector<float> stored(const ReplayBuffer& b) {
  BatchStorage s;
  s.resize(uint32_t(b.size()), 1, 1, 1);
  b.read_into(0, uint32_t(b.size()), s, 0);
  return s.obs;
}

// A buffer of 10 with a protected demonstration episode (100..102) and a ring of 7 that has
// wrapped: episodes 2..5 of 3 steps leave the newest 7 ring steps.
ReplayBuffer wrapped() {
  ReplayBuffer b(1, 1, 10);
  add_episode(b, 1, 3, true, /*demo=*/true);
  b.protect_stored();
  for (int e = 2; e <= 5; ++e) add_episode(b, e, 3, e % 2 == 0);
  return b;
}

}  // namespace

TEST_CASE("read_into gives the stored transitions in insertion order, demonstrations first", "[replay][read]") {
  const ReplayBuffer b = wrapped();
  CHECK(stored(b) == std::vector<float>{100, 101, 102, 302, 400, 401, 402, 500, 501, 502});
  // The most recent part, at an offset into the rows of out.
  BatchStorage s;
  s.resize(5, 1, 1, 1);
  b.read_into(b.size() - 3, 3, s, 2);
  CHECK(std::vector<float>(s.obs.begin() + 2, s.obs.end()) == std::vector<float>{500, 501, 502});
  CHECK((s.valid[2] == 1 && s.is_demo[2] == 0 && s.next_obs[4] == 503));
  b.read_into(0, 1, s, 0);
  CHECK((s.obs[0] == 100 && s.is_demo[0] == 1));
  // Past the end is refused, however it is asked.
  CHECK_THROWS_AS(b.read_into(8, 3, s, 0), std::out_of_range);
  CHECK_THROWS_AS(b.read_into(11, 0, s, 0), std::out_of_range);
  CHECK_THROWS_AS(b.read_into(~size_t(0), 2, s, 0), std::out_of_range);
  CHECK_NOTHROW(b.read_into(10, 0, s, 0));
}

TEST_CASE("a smaller capacity keeps the demonstrations and the newest ring steps, and fills on in order",
          "[replay][capacity]") {
  ReplayBuffer b = wrapped();
  b.set_capacity(6);
  CHECK((b.capacity() == 6 && b.size() == 6 && b.demo_count() == 3));
  CHECK(stored(b) == std::vector<float>{100, 101, 102, 500, 501, 502});
  add_episode(b, 6, 2, true);  // evicts 500 and 501, never a demonstration
  CHECK(stored(b) == std::vector<float>{100, 101, 102, 502, 600, 601});
  BatchStorage s;
  s.resize(40, 1, 1, 1);
  siglab::sdk::Rng rng(5);
  b.sample_demos_into(rng, 40, s, 0);
  for (float o : s.obs) CHECK((o >= 100 && o <= 102));
  // Below the protected prefix (or 0) is refused and the buffer stays as it was.
  CHECK_THROWS_AS(b.set_capacity(2), std::invalid_argument);
  CHECK_THROWS_AS(b.set_capacity(0), std::invalid_argument);
  CHECK((b.capacity() == 6 && stored(b) == std::vector<float>{100, 101, 102, 502, 600, 601}));
}

TEST_CASE("a larger capacity keeps everything and evicts nothing until it is full", "[replay][capacity]") {
  ReplayBuffer b = wrapped();
  b.set_capacity(14);
  CHECK(stored(b) == std::vector<float>{100, 101, 102, 302, 400, 401, 402, 500, 501, 502});
  add_episode(b, 6, 4, false);
  CHECK(b.size() == 14);
  add_episode(b, 7, 1, false);
  CHECK(stored(b) == std::vector<float>{100, 101, 102, 400, 401, 402, 500, 501, 502, 600, 601, 602, 603, 700});
}

TEST_CASE("windows after a resize stop where the episodes end and never cross into another", "[replay][capacity]") {
  ReplayBuffer b(1, 1, 30);
  for (int e = 1; e <= 6; ++e) add_episode(b, e, 5, e % 2 == 0);
  b.set_capacity(12);  // keeps 403, 404 (the cut episode's end), then episodes 5 and 6
  for (int e = 7; e <= 8; ++e) add_episode(b, e, 3, true);  // wraps the new ring
  const std::vector<int> length = {0, 5, 5, 5, 5, 5, 5, 3, 3};
  const uint32_t n = 400, L = 4;
  BatchStorage s;
  s.resize(n, L, 1, 1);
  siglab::sdk::Rng rng(6);
  b.sample_into(rng, n, L, s, 0);
  for (uint32_t i = 0; i < n; ++i) {
    const int first = int(s.obs[i * L]), episode = first / 100;
    for (uint32_t j = 0; j < L; ++j) {
      // A step exists while its episode goes on; the newest stored step (803) ends every window.
      const bool exists = first % 100 + int(j) < length[episode];
      INFO("window from " << first << ", step " << j);
      REQUIRE(s.valid[i * L + j] == (exists ? 1 : 0));
      if (exists) REQUIRE(int(s.obs[i * L + j]) == first + int(j));
    }
  }
}

TEST_CASE("the episode in progress keeps its stored steps across a resize and gets its returns", "[replay][capacity]") {
  ReplayBuffer b(1, 1, 8);
  add_episode(b, 1, 4, true);
  const float a = 0.0f;
  for (float o : {200.0f, 201.0f}) b.add(&o, &a, -1.0f, &o, 1.0f, false, false);  // still open
  b.set_capacity(3);  // keeps 103, 200, 201
  const float o = 202;
  b.add(&o, &a, -1.0f, &o, 0.0f, false, false);  // evicts 103
  b.end_episode(true, 0.9);
  CHECK(stored(b) == std::vector<float>{200, 201, 202});
  BatchStorage s;
  s.resize(3, 1, 1, 1);
  b.read_into(0, 3, s, 0);
  CHECK(s.mc_return[0] == Approx(-1 - 0.9 - 0.81));
  CHECK(s.mc_return[2] == Approx(-1));
}

TEST_CASE("a resized buffer saves and loads at its new capacity", "[replay][capacity][checkpoint]") {
  ReplayBuffer a = wrapped();
  a.set_capacity(7);
  siglab::nn::ByteWriter w;
  a.save(w);
  const auto bytes = w.take();
  ReplayBuffer b(1, 1, 10);
  b.set_capacity(7);
  siglab::nn::ByteReader r(bytes);
  b.load(r);
  CHECK(stored(b) == stored(a));
  ReplayBuffer c(1, 1, 10);
  siglab::nn::ByteReader r2(bytes);
  CHECK_THROWS_WITH(c.load(r2), Catch::Contains("other dimensions or capacity"));
}
