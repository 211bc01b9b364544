#include <siglab/nn/gemm.hpp>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace siglab::nn {

#if defined(__AVX512F__)
namespace {

// B(kk, j) of the product: b[kk + j ldb] (NN) or x[j + kk ldb] (NT, B = X^T).
template <bool kTransposed>
inline float b_at(const float* b, long ldb, int kk, int j) {
  return kTransposed ? b[j + kk * ldb] : b[kk + j * ldb];
}

// C(32 x kCols) (+)= A(32 x k) B(k x kCols) at the given corners, then (where given) + bias and
// ReLU on the registers before they are stored: the same operations, in the same order, as a
// separate pass over C, without reading C back.
template <int kCols, bool kTransposed>
inline void tile(const float* a, long lda, const float* b, long ldb, float* c, long ldc, int k, bool accumulate,
                 const Epilogue& epilogue) {
  __m512 top[kCols], bottom[kCols];
  for (int j = 0; j < kCols; ++j) {
    top[j] = accumulate ? _mm512_loadu_ps(c + j * ldc) : _mm512_setzero_ps();
    bottom[j] = accumulate ? _mm512_loadu_ps(c + j * ldc + 16) : _mm512_setzero_ps();
  }
  for (int kk = 0; kk < k; ++kk) {
    const __m512 a0 = _mm512_loadu_ps(a + kk * lda), a1 = _mm512_loadu_ps(a + kk * lda + 16);
    for (int j = 0; j < kCols; ++j) {
      const __m512 bj = _mm512_set1_ps(b_at<kTransposed>(b, ldb, kk, j));
      top[j] = _mm512_fmadd_ps(a0, bj, top[j]);
      bottom[j] = _mm512_fmadd_ps(a1, bj, bottom[j]);
    }
  }
  if (epilogue.bias) {
    const __m512 b0 = _mm512_loadu_ps(epilogue.bias), b1 = _mm512_loadu_ps(epilogue.bias + 16);
    for (int j = 0; j < kCols; ++j) {
      top[j] = _mm512_add_ps(top[j], b0);
      bottom[j] = _mm512_add_ps(bottom[j], b1);
    }
  }
  if (epilogue.relu) {
    // max(0, x) with x second: where x is NaN the instruction returns its second operand, so a
    // NaN passes on (as Eigen's cwiseMax(0) and std::max(x, 0) pass it), and the finite-loss
    // check downstream still sees it. max(x, 0) would turn it into 0.
    const __m512 zero = _mm512_setzero_ps();
    for (int j = 0; j < kCols; ++j) {
      top[j] = _mm512_max_ps(zero, top[j]);
      bottom[j] = _mm512_max_ps(zero, bottom[j]);
    }
  }
  for (int j = 0; j < kCols; ++j) {
    _mm512_storeu_ps(c + j * ldc, top[j]);
    _mm512_storeu_ps(c + j * ldc + 16, bottom[j]);
  }
}

// Row blocks of 32 outside (A's 32 x k panel stays in L1 while B's columns stream past it),
// columns in tiles of 12, then 4, then 1.
template <bool kTransposed>
void product(const float* a, long lda, const float* b, long ldb, float* c, long ldc, int m, int k, int n,
             bool accumulate, const Epilogue& epilogue = {}) {
  const auto column = [&](int j) { return kTransposed ? b + j : b + j * ldb; };
  for (int i = 0; i < m; i += 32) {
    const Epilogue rows{epilogue.bias ? epilogue.bias + i : nullptr, epilogue.relu};
    int j = 0;
    for (; j + 12 <= n; j += 12)
      tile<12, kTransposed>(a + i, lda, column(j), ldb, c + i + j * ldc, ldc, k, accumulate, rows);
    for (; j + 4 <= n; j += 4) tile<4, kTransposed>(a + i, lda, column(j), ldb, c + i + j * ldc, ldc, k, accumulate, rows);
    for (; j < n; ++j) tile<1, kTransposed>(a + i, lda, column(j), ldb, c + i + j * ldc, ldc, k, accumulate, rows);
  }
}

}  // namespace
#endif

bool gemm_nn(ConstMatMap a, ConstMatMap b, MatMap c, bool accumulate, const Epilogue& epilogue) {
#if defined(__AVX512F__)
  if (c.rows() % 32 != 0 || a.rows() != c.rows() || a.cols() != b.rows() || b.cols() != c.cols()) return false;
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
#if defined(__AVX512F__)
  if (c.rows() % 32 != 0 || a.rows() != c.rows() || a.cols() != x.cols() || x.rows() != c.cols()) return false;
  product<true>(a.data(), a.outerStride(), x.data(), x.outerStride(), c.data(), c.outerStride(),
                static_cast<int>(c.rows()), static_cast<int>(a.cols()), static_cast<int>(c.cols()), accumulate);
  return true;
#else
  (void)a, (void)x, (void)c, (void)accumulate;
  return false;
#endif
}

}  // namespace siglab::nn
