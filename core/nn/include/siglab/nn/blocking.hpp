// siglab nn: Eigen's matrix-product blocking, fixed instead of read from the CPU.
//
// Eigen sizes the blocks of a general product from the L1, L2 and L3 sizes it reads through CPUID.
// A product whose depth exceeds its block is summed in pieces, in another order than an unsplit
// one, so the same seed gave other bits on a CPU with other caches: with a 48 KiB L1d Eigen splits
// a depth of 992 (CQL's conservative term) or 768 differently from a 32 KiB one (docs/results.md,
// "Reproducing a row bit for bit"). Fixing the sizes leaves a build's numbers depending on its
// instruction set alone. The values are a 32 KiB-L1d CPU's (Haswell to Zen 4): on those nothing
// changes, and on a 48 KiB one only products deeper than batches of 512 (CQL's) are summed anew.
#pragma once

#include <cstddef>

namespace siglab::nn {

struct EigenCacheSizes {
  std::ptrdiff_t l1, l2, l3;
};
inline constexpr EigenCacheSizes kPinnedEigenCacheSizes{32 * 1024, 512 * 1024, 32 * 1024 * 1024};

// Sets Eigen's cache sizes to kPinnedEigenCacheSizes, once; thread-safe. Every layer's constructor
// calls it: Eigen keeps the setting per shared library (a plugin has its own, its symbols hidden),
// and a plugin builds its networks before its first product.
void pin_eigen_blocking();

}  // namespace siglab::nn
