// Steady-state SAC/TD3 updates and act() make no heap allocation: workspaces are sized once and
// Eigen's GEMM blocks live on the stack (core/nn/CMakeLists.txt). malloc is interposed in this
// executable only (glibc resolves the process's malloc to ours) and counts calls while armed.
#include "algo_test_util.hpp"

#include "sac.hpp"
#include "td3.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <cstddef>

extern "C" void* __libc_malloc(std::size_t size);

namespace {
std::atomic<bool> armed{false};
std::atomic<long> calls{0};
}  // namespace

extern "C" void* malloc(std::size_t size) {
  if (armed.load(std::memory_order_relaxed)) calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}

namespace {
template <class F>
long mallocs_during(F&& f) {
  calls = 0;
  armed = true;
  f();
  armed = false;
  return calls.load();
}
}  // namespace

using namespace siglab;

TEST_CASE("the interposed malloc counts allocations", "[nn][alloc]") {
  const long n = mallocs_during([] {
    std::vector<float>* v = new std::vector<float>(1000);
    delete v;
  });
  CHECK(n >= 1);
}

TEST_CASE("SAC update and act allocate nothing once warm (batch 256, hidden 256-256)", "[nn][alloc]") {
  algorithms::SacConfig c = algorithms::SacConfig::defaults();
  c.auto_alpha = true;
  algorithms::Sac sac(c, 27, 4, 1);
  test::FakeBatch b(256, 27, 4, 2);
  float act[4];
  for (int k = 0; k < 2; ++k) {
    sac.update(b.view, nullptr, k);
    sac.act(b.obs.data(), 1, false, act);
    sac.act(b.obs.data(), 1, true, act);
  }
  CHECK(mallocs_during([&] {
          for (int k = 0; k < 3; ++k) {
            sac.update(b.view, nullptr, k);
            sac.act(b.obs.data(), 1, false, act);
            sac.act(b.obs.data(), 1, true, act);
          }
        }) == 0);
}

TEST_CASE("TD3 update and act allocate nothing once warm", "[nn][alloc]") {
  algorithms::Td3 td3(algorithms::Td3Config::defaults(), 3, 1, 1);
  test::FakeBatch b(256, 3, 1, 2);
  float act[1];
  for (int k = 0; k < 2; ++k) {
    td3.update(b.view, nullptr, k);
    td3.act(b.obs.data(), 1, false, act);
  }
  CHECK(mallocs_during([&] {
          for (int k = 0; k < 4; ++k) {
            td3.update(b.view, nullptr, k);
            td3.act(b.obs.data(), 1, false, act);
          }
        }) == 0);
}
