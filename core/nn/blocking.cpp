#include <siglab/nn/blocking.hpp>

#include <Eigen/Core>

namespace siglab::nn {

void pin_eigen_blocking() {
  // A function-local static: initialised exactly once, and other threads wait for it.
  static const bool pinned = [] {
    Eigen::setCpuCacheSizes(kPinnedEigenCacheSizes.l1, kPinnedEigenCacheSizes.l2, kPinnedEigenCacheSizes.l3);
    return true;
  }();
  (void)pinned;
}

}  // namespace siglab::nn
