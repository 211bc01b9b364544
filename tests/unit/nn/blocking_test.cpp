// Eigen's blocking is fixed by the first layer built, whatever the CPU's caches. Its own
// executable: the pin happens once per process, so no other test may build a layer before this
// one sets other sizes, as a CPU with other caches would have.
#include <siglab/nn/blocking.hpp>
#include <siglab/nn/dense.hpp>

#include <Eigen/Core>
#include <catch2/catch.hpp>

using namespace siglab;

TEST_CASE("the first layer fixes Eigen's cache sizes, so products are blocked alike on every CPU",
          "[nn][blocking]") {
  Eigen::setCpuCacheSizes(48 * 1024, 1024 * 1024, 520192 * 1024);  // what Eigen reads on a Zen 5 VM
  REQUIRE(Eigen::l1CacheSize() == 48 * 1024);
  const nn::Dense layer(4, 32, nn::Activation::relu, 0);
  CHECK(Eigen::l1CacheSize() == nn::kPinnedEigenCacheSizes.l1);
  CHECK(Eigen::l2CacheSize() == nn::kPinnedEigenCacheSizes.l2);
  CHECK(Eigen::l3CacheSize() == nn::kPinnedEigenCacheSizes.l3);
  CHECK(layer.out == 32);
}
