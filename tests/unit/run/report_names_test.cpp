// The ABI's naming rule for what plugins report (scalar keys [a-z0-9_/.], event kinds [a-z0-9_],
// 1 to 63 bytes), enforced in the SDK at the call and in the host at its callback.
#include <catch2/catch.hpp>

#include <siglab/run/metrics.hpp>

#include <siglab/sdk/context.hpp>

#include <string>

TEST_CASE("scalar keys and event kinds follow the ABI's rule", "[sdk][names]") {
  using siglab::sdk::valid_event_kind;
  using siglab::sdk::valid_scalar_key;
  for (const char* ok : {"loss/critic", "sig/l_ssg", "a.b_c/0", "x"}) {
    INFO(ok);
    CHECK(valid_scalar_key(ok));
  }
  const std::string k63(63, 'k'), k64(64, 'k');
  CHECK(valid_scalar_key(k63.c_str()));
  CHECK_FALSE(valid_scalar_key(k64.c_str()));
  for (const char* bad : {"", "Loss/critic", "loss critic", "loss-critic", "q'", "\xc3\xa9"}) {
    INFO(bad);
    CHECK_FALSE(valid_scalar_key(bad));
  }
  CHECK_FALSE(valid_scalar_key(nullptr));
  CHECK(valid_event_kind("switch"));
  CHECK(valid_event_kind("l0"));
  CHECK_FALSE(valid_event_kind("sig/l0"));  // no path separators in a kind
  CHECK_FALSE(valid_event_kind(""));
}

TEST_CASE("sdk::Host refuses a bad scalar key or event kind at the call, host or not", "[sdk][names]") {
  const siglab::sdk::Host host;
  CHECK_NOTHROW(host.report("loss/critic", 1.0));
  CHECK_THROWS_WITH(host.report("Loss/Critic", 1.0), Catch::Contains("scalar key \"Loss/Critic\" breaks the rule"));
  CHECK_THROWS_AS(host.event("bad kind", "{}"), siglab::sdk::Error);
}

TEST_CASE("the host stores no badly named scalar and fails the period naming it", "[run][names]") {
  siglab::run::MetricAccumulator m;
  m.add_reported("loss/critic", 2.0);
  m.add_reported("loss critic", 3.0);
  CHECK_THROWS_WITH(m.take_means(), Catch::Contains("scalar key \"loss critic\""));
  // The next period starts clean: the good key's sum was kept, the bad one never entered.
  const auto means = m.take_means();
  REQUIRE(means.size() == 1);
  CHECK(means[0].first == "loss/critic");
}
