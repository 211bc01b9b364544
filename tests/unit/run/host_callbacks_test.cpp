// The trainer's host callbacks as a generator sees them through the SDK: the sampler reads the
// real buffer in insertion order and refuses a read past its end with the reason (last_error),
// and the sink refuses a non-finite transition, stores none of its batch, and says why.
#include <catch2/catch.hpp>

#include <siglab/run/host_callbacks.hpp>
#include <siglab/sdk/callbacks.hpp>

#include <limits>
#include <vector>

using namespace siglab;

namespace {

// Steps 0..n-1 of one open episode, obs = next_obs - 1 = the step's index.
void fill(rl::ReplayBuffer& b, int n) {
  for (int i = 0; i < n; ++i) {
    const float o = float(i), no = o + 1, a = 0.0f;
    b.add(&o, &a, 0.0f, &no, 1.0f, false, false);
  }
}

std::vector<float> obs_of(const siglab_batch& b) { return std::vector<float>(b.obs, b.obs + b.n); }

}  // namespace

TEST_CASE("sampler.read hands out the stored transitions in order, the newest part at first = size - n", "[run][abi]") {
  rl::ReplayBuffer real(1, 1, 8);
  fill(real, 11);  // the ring wrapped: 3..10 are stored
  sdk::Rng rng(1);
  run::SamplerContext ctx;
  ctx.buffer = &real;
  ctx.rng = &rng;
  const siglab_sampler table = run::sampler_table(ctx);
  const sdk::Sampler sampler(&table);
  REQUIRE(sampler.can_read());
  CHECK(obs_of(sampler.read(0, 8)) == std::vector<float>{3, 4, 5, 6, 7, 8, 9, 10});
  const siglab_batch recent = sampler.read(sampler.size() - 3, 3);
  CHECK(obs_of(recent) == std::vector<float>{8, 9, 10});
  CHECK((recent.seq_len == 1 && recent.valid[2] == 1 && recent.next_obs[2] == 11));
  CHECK(table.last_error(table.context) == nullptr);
  // Past the end: refused with the reason, through last_error and the SDK's exception.
  try {
    sampler.read(6, 3);
    FAIL("a read past the end was not refused");
  } catch (const sdk::Error& e) {
    CHECK(e.status() == SIGLAB_E_INVALID_ARGUMENT);
    CHECK(std::string(e.what()) ==
          "host callback failed: sampler.read: read: transitions [6, 9) of the 8 stored: first + n must be at most the "
          "size, n at least 1");
  }
  CHECK_THROWS_WITH(sampler.read(0, 0), Catch::Contains("n at least 1"));
  CHECK_THROWS_WITH(sampler.read(std::numeric_limits<uint64_t>::max(), 2), Catch::Contains("first + n must be at most"));
  // The next call that succeeds clears it.
  CHECK(obs_of(sampler.sample_distinct(8)).size() == 8);
  CHECK(table.last_error(table.context) == nullptr);
}

TEST_CASE("the sampler names an empty buffer", "[run][abi]") {
  rl::ReplayBuffer real(1, 1, 8);
  sdk::Rng rng(1);
  run::SamplerContext ctx;
  ctx.buffer = &real;
  ctx.rng = &rng;
  const siglab_sampler table = run::sampler_table(ctx);
  CHECK_THROWS_WITH(sdk::Sampler(&table).sample(2), "host callback failed: sampler.sample: sample: the buffer holds no "
                                                    "transition yet");
}

TEST_CASE("the sink refuses a non-finite imagined transition whole and says which through last_error", "[run][abi]") {
  rl::ReplayBuffer imagined(2, 1, 16);
  run::SinkContext ctx;
  ctx.imagined = &imagined;
  const siglab_transition_sink table = run::sink_table(ctx);
  const sdk::TransitionSink sink(&table);
  std::vector<float> obs(10, 0.0f), next(10, 1.0f), act(5, 0.0f), reward(5, 0.0f), mask(5, 1.0f);
  siglab_batch b{};
  b.struct_size = sizeof b;
  b.n = 5;
  b.seq_len = 1;
  b.obs_dim = 2;
  b.act_dim = 1;
  b.obs = obs.data();
  b.act = act.data();
  b.reward = reward.data();
  b.next_obs = next.data();
  b.mask = mask.data();
  sink.append(b);
  CHECK((imagined.size() == 5 && ctx.appended == 5));
  reward[3] = std::numeric_limits<float>::quiet_NaN();
  try {
    sink.append(b);
    FAIL("a NaN reward was stored");
  } catch (const sdk::Error& e) {
    CHECK(e.status() == SIGLAB_E_NUMERIC);
    CHECK(std::string(e.what()) == "host callback failed: sink.append: imagined transition 3 of 5 has a non-finite reward");
  }
  CHECK((imagined.size() == 5 && ctx.appended == 5));  // nothing of the refused batch
  CHECK(ctx.error == "imagined transition 3 of 5 has a non-finite reward");
  reward[3] = 0.0f;
  sink.append(b);
  CHECK(table.last_error(table.context) == nullptr);
  b.obs_dim = 3;
  CHECK_THROWS_WITH(sink.append(b), "host callback failed: sink.append: the imagined batch's shape does not match the task");
}
