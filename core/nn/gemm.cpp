#include <siglab/nn/gemm.hpp>

#if defined(__AVX512F__) || (defined(__AVX2__) && defined(__FMA__))
#include <immintrin.h>
#define SIGLAB_GEMM_KERNEL 1
#endif

namespace siglab::nn {

#if defined(SIGLAB_GEMM_KERNEL)
namespace {

// The vector the kernel runs on: 16 floats of AVX-512 (32 registers: a 32 x 12 tile of C in 24),
// else 8 of AVX2 with FMA (16 registers: a 16 x 6 tile in 12, as BLIS's Haswell kernel holds).
// One tile template serves both; only these few operations differ.
#if defined(__AVX512F__)
struct Vec {
  using type = __m512;
  static constexpr int kLanes = 16, kWideCols = 12;
  static type load(const float* p) { return _mm512_loadu_ps(p); }
  static void store(float* p, type v) { _mm512_storeu_ps(p, v); }
  static type zero() { return _mm512_setzero_ps(); }
  static type broadcast(float x) { return _mm512_set1_ps(x); }
  static type fmadd(type a, type b, type c) { return _mm512_fmadd_ps(a, b, c); }
  static type add(type a, type b) { return _mm512_add_ps(a, b); }
  static type max(type a, type b) { return _mm512_max_ps(a, b); }
};
#else
struct Vec {
  using type = __m256;
  static constexpr int kLanes = 8, kWideCols = 6;
  static type load(const float* p) { return _mm256_loadu_ps(p); }
  static void store(float* p, type v) { _mm256_storeu_ps(p, v); }
  static type zero() { return _mm256_setzero_ps(); }
  static type broadcast(float x) { return _mm256_set1_ps(x); }
  static type fmadd(type a, type b, type c) { return _mm256_fmadd_ps(a, b, c); }
  static type add(type a, type b) { return _mm256_add_ps(a, b); }
  static type max(type a, type b) { return _mm256_max_ps(a, b); }
};
#endif
constexpr int kTileRows = 2 * Vec::kLanes;  // two vectors of A's column per reduction step

// B(kk, j) of the product: b[kk + j ldb] (NN) or x[j + kk ldb] (NT, B = X^T).
template <bool kTransposed>
inline float b_at(const float* b, long ldb, int kk, int j) {
  return kTransposed ? b[j + kk * ldb] : b[kk + j * ldb];
}

// C(kTileRows x kCols) (+)= A(kTileRows x k) B(k x kCols) at the given corners, then (where given)
// + bias and ReLU on the registers before they are stored: the same operations, in the same order,
// as a separate pass over C, without reading C back.
template <int kCols, bool kTransposed>
inline void tile(const float* a, long lda, const float* b, long ldb, float* c, long ldc, int k, bool accumulate,
                 const Epilogue& epilogue) {
  constexpr int h = Vec::kLanes;
  typename Vec::type top[kCols], bottom[kCols];
  for (int j = 0; j < kCols; ++j) {
    top[j] = accumulate ? Vec::load(c + j * ldc) : Vec::zero();
    bottom[j] = accumulate ? Vec::load(c + j * ldc + h) : Vec::zero();
  }
  for (int kk = 0; kk < k; ++kk) {
    const typename Vec::type a0 = Vec::load(a + kk * lda), a1 = Vec::load(a + kk * lda + h);
    for (int j = 0; j < kCols; ++j) {
      const typename Vec::type bj = Vec::broadcast(b_at<kTransposed>(b, ldb, kk, j));
      top[j] = Vec::fmadd(a0, bj, top[j]);
      bottom[j] = Vec::fmadd(a1, bj, bottom[j]);
    }
  }
  if (epilogue.bias) {
    const typename Vec::type b0 = Vec::load(epilogue.bias), b1 = Vec::load(epilogue.bias + h);
    for (int j = 0; j < kCols; ++j) {
      top[j] = Vec::add(top[j], b0);
      bottom[j] = Vec::add(bottom[j], b1);
    }
  }
  if (epilogue.relu) {
    // max(0, x) with x second: where x is NaN the instruction returns its second operand, so a
    // NaN passes on (as Eigen's cwiseMax(0) and std::max(x, 0) pass it), and the finite-loss
    // check downstream still sees it. max(x, 0) would turn it into 0.
    const typename Vec::type zero = Vec::zero();
    for (int j = 0; j < kCols; ++j) {
      top[j] = Vec::max(zero, top[j]);
      bottom[j] = Vec::max(zero, bottom[j]);
    }
  }
  for (int j = 0; j < kCols; ++j) {
    Vec::store(c + j * ldc, top[j]);
    Vec::store(c + j * ldc + h, bottom[j]);
  }
}

// Row blocks of kTileRows outside (A's panel stays in L1 while B's columns stream past it),
// columns in tiles of kWideCols, then 4, then 1.
template <bool kTransposed>
void product(const float* a, long lda, const float* b, long ldb, float* c, long ldc, int m, int k, int n,
             bool accumulate, const Epilogue& epilogue = {}) {
  constexpr int wide = Vec::kWideCols;
  const auto column = [&](int j) { return kTransposed ? b + j : b + j * ldb; };
  for (int i = 0; i < m; i += kTileRows) {
    const Epilogue rows{epilogue.bias ? epilogue.bias + i : nullptr, epilogue.relu};
    int j = 0;
    for (; j + wide <= n; j += wide)
      tile<wide, kTransposed>(a + i, lda, column(j), ldb, c + i + j * ldc, ldc, k, accumulate, rows);
    for (; j + 4 <= n; j += 4) tile<4, kTransposed>(a + i, lda, column(j), ldb, c + i + j * ldc, ldc, k, accumulate, rows);
    for (; j < n; ++j) tile<1, kTransposed>(a + i, lda, column(j), ldb, c + i + j * ldc, ldc, k, accumulate, rows);
  }
}

}  // namespace

int gemm_row_multiple() { return kTileRows; }
#else
int gemm_row_multiple() { return 0; }
#endif

bool gemm_nn(ConstMatMap a, ConstMatMap b, MatMap c, bool accumulate, const Epilogue& epilogue) {
#if defined(SIGLAB_GEMM_KERNEL)
  if (c.rows() % kTileRows != 0 || a.rows() != c.rows() || a.cols() != b.rows() || b.cols() != c.cols()) return false;
  product<false>(a.data(), a.outerStride(), b.data(), b.outerStride(), c.data(), c.outerStride(),
                 static_cast<int>(c.rows()), static_cast<int>(a.cols()), static_cast<int>(c.cols()), accumulate,
                 epilogue);
  return true;
#else
  (void)a, (void)b, (void)c, (void)accumulate, (void)epilogue;
  return false;
#endif
}

bool gemm_nt(ConstMatMap a, ConstMatMap x, MatMap c, bool accumulate) {
#if defined(SIGLAB_GEMM_KERNEL)
  if (c.rows() % kTileRows != 0 || a.rows() != c.rows() || a.cols() != x.cols() || x.rows() != c.cols()) return false;
  product<true>(a.data(), a.outerStride(), x.data(), x.outerStride(), c.data(), c.outerStride(),
                static_cast<int>(c.rows()), static_cast<int>(a.cols()), static_cast<int>(c.cols()), accumulate);
  return true;
#else
  (void)a, (void)x, (void)c, (void)accumulate;
  return false;
#endif
}

}  // namespace siglab::nn
