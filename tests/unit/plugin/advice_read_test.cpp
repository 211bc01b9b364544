// The host's rule for a generator's advice across minor versions: the ABI 1.3 fields count only
// from a generator that declares 1.3 and returns a struct_size that covers them.
#include <catch2/catch.hpp>

#include <siglab/plugin/instances.hpp>

#include <cstddef>

namespace {

siglab_advice advice_with(uint32_t struct_size) {
  siglab_advice a{};
  a.struct_size = struct_size;
  a.horizon = 5;
  a.imagined_capacity = 4000;
  a.updates_per_step = 20;
  return a;
}

constexpr uint32_t kV11 = (1u << 16) | 1u, kV12 = (1u << 16) | 2u, kV13 = (1u << 16) | 3u;

}  // namespace

TEST_CASE("the advice's 1.3 fields count from a 1.3 generator whose struct covers them, else read 0", "[plugin][abi]") {
  const siglab_advice v13 = siglab::plugin::advice_as_read(advice_with(sizeof(siglab_advice)), kV13);
  CHECK((v13.imagined_capacity == 4000 && v13.updates_per_step == 20 && v13.horizon == 5));
  // A 1.1 or 1.2 generator: whatever those bytes hold, the host takes its defaults.
  for (uint32_t v : {kV11, kV12}) {
    const siglab_advice old = siglab::plugin::advice_as_read(advice_with(sizeof(siglab_advice)), v);
    CHECK((old.imagined_capacity == 0 && old.updates_per_step == 0 && old.horizon == 5));
  }
  // A 1.3 generator that returns a shorter struct: only the fields it covers.
  const uint32_t to_capacity = uint32_t(offsetof(siglab_advice, imagined_capacity) + sizeof(uint64_t));
  const siglab_advice part = siglab::plugin::advice_as_read(advice_with(to_capacity), kV13);
  CHECK((part.imagined_capacity == 4000 && part.updates_per_step == 0));
  const siglab_advice none = siglab::plugin::advice_as_read(advice_with(uint32_t(offsetof(siglab_advice, imagined_capacity))), kV13);
  CHECK((none.imagined_capacity == 0 && none.updates_per_step == 0));
}
