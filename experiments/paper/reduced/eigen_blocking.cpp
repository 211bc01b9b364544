// Does Eigen's matrix product give the same bits on CPUs with other cache sizes? Eigen sizes its
// GEMM blocking from the cache sizes it reads from CPUID at run time, and a product split along
// its depth (k) sums in another order. This computes the three product forms of a dense layer
// (dense.cpp: Y = W X, dW = G X^T, dX = W^T G) over a grid of shapes that covers the layers here
// (widths 1-256; batches 1-1024, 992 being CQL's chunk of 32 states x 31 actions), once with this
// CPU's cache sizes and once with each listed CPU model's (Eigen::setCpuCacheSizes: the same code
// path, fed another CPU's sizes), and counts the products whose bits differ. reproducibility.sh
// compiles it like a SIGLAB_NATIVE=OFF build (plain x86-64, SSE2) and with -march=native.
#include <Eigen/Core>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <set>
#include <string>
#include <vector>

namespace {

using Mat = Eigen::MatrixXf;

struct CacheSizes {
  const char* cpu;
  std::ptrdiff_t l1, l2, l3;  // bytes: L1 data, L2 per core, L3
};

// Per-core L1d and L2, and an L3 of the part's usual size (public data sheets).
const CacheSizes kCpus[] = {
    {"Haswell (32K/256K/8M)", 32 << 10, 256 << 10, 8 << 20},
    {"Skylake-SP (32K/1M/22M)", 32 << 10, 1 << 20, 22 << 20},
    {"Ice Lake/Rocket Lake (48K/1.25M/24M)", 48 << 10, 1280 << 10, 24 << 20},
    {"Sapphire Rapids (48K/2M/60M)", 48 << 10, 2 << 20, 60 << 20},
    {"Zen 2/3 (32K/512K/32M)", 32 << 10, 512 << 10, 32 << 20},
    {"Zen 4 (32K/1M/32M)", 32 << 10, 1 << 20, 32 << 20},
    {"Zen 5 (48K/1M/32M)", 48 << 10, 1 << 20, 32 << 20},
};

Mat random_matrix(int rows, int cols, uint64_t& state) {
  Mat m(rows, cols);
  for (int i = 0; i < m.size(); ++i) {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    m.data()[i] = float(double(state >> 40) / double(1 << 24) * 2.0 - 1.0);
  }
  return m;
}

uint64_t hash_of(const Mat& m) {
  uint64_t h = 1469598103934665603ull;
  for (int i = 0; i < m.size(); ++i) {
    uint32_t bits;
    std::memcpy(&bits, m.data() + i, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  }
  return h;
}

struct Shape {
  int out, in, batch;
};

// The three products of a layer W (out x in) on a batch, hashed together per shape.
std::vector<uint64_t> run_all(const std::vector<Shape>& shapes) {
  std::vector<uint64_t> hashes;
  uint64_t state = 88172645463325252ull;
  for (const Shape& s : shapes) {
    const Mat w = random_matrix(s.out, s.in, state), x = random_matrix(s.in, s.batch, state),
              g = random_matrix(s.out, s.batch, state);
    Mat y(s.out, s.batch), dw(s.out, s.in), dx(s.in, s.batch);
    y.noalias() = w * x;
    dw.noalias() = g * x.transpose();
    dx.noalias() = w.transpose() * g;
    hashes.push_back(hash_of(y) ^ (hash_of(dw) * 3) ^ (hash_of(dx) * 7));
  }
  return hashes;
}

}  // namespace

int main() {
  std::vector<Shape> shapes;
  for (int out : {1, 2, 7, 32, 64, 200, 256})
    for (int in : {2, 7, 42, 64, 200, 256})
      for (int batch : {1, 10, 256, 512, 768, 992, 1024}) shapes.push_back({out, in, batch});
  std::printf("this cpu, as Eigen reads it: L1 %td K, L2 %td K, L3 %td K; %s\n", Eigen::l1CacheSize() >> 10,
              Eigen::l2CacheSize() >> 10, Eigen::l3CacheSize() >> 10, Eigen::SimdInstructionSetsInUse());
  const std::ptrdiff_t l1 = Eigen::l1CacheSize(), l2 = Eigen::l2CacheSize(), l3 = Eigen::l3CacheSize();
  const std::vector<uint64_t> reference = run_all(shapes);
  int differing_cpus = 0;
  for (const CacheSizes& c : kCpus) {
    Eigen::setCpuCacheSizes(c.l1, c.l2, c.l3);
    const std::vector<uint64_t> h = run_all(shapes);
    // Which batches (the depth of dW = G X^T) and widths (the depth of the other two) are involved.
    int differ = 0;
    std::set<int> batches, outs;
    for (size_t i = 0; i < shapes.size(); ++i)
      if (h[i] != reference[i]) {
        ++differ;
        batches.insert(shapes[i].batch);
        outs.insert(shapes[i].out);
      }
    differing_cpus += differ > 0;
    std::string which;
    if (differ) {
      which = ", batches";
      // Appended piecewise: `" " + std::to_string(...)` trips GCC 12's false -Wrestrict (PR 105329).
      for (int b : batches) which.append(" ").append(std::to_string(b));
      which += ", widths out";
      for (int o : outs) which.append(" ").append(std::to_string(o));
    }
    std::printf("%-40s %3d of %zu shapes differ%s\n", c.cpu, differ, shapes.size(), which.c_str());
  }
  Eigen::setCpuCacheSizes(l1, l2, l3);
  std::printf("cache sizes that change some product's bits: %d of %zu\n", differing_cpus, std::size(kCpus));
  return 0;
}
