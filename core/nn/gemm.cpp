#include <siglab/nn/gemm.hpp>

#include <algorithm>
#include <vector>

#if defined(__AVX512F__) || (defined(__AVX2__) && defined(__FMA__))
#include <immintrin.h>
#define SIGLAB_GEMM_KERNEL 1
#endif
// The input gradient's panels: with AVX-512 only. With AVX2 (measured as AVX2 code on a Zen 5 and,
// earlier, on a Zen 3) the transposes cost what the tiles gain over Eigen's AVX2 kernel.
#if defined(__AVX512F__)
#define SIGLAB_GEMM_TN 1
#endif

namespace siglab::nn {

#if defined(SIGLAB_GEMM_KERNEL)
// GCC 12's unpack and shuffle intrinsics start from an "undefined" vector written `__m512 __Y = __Y;`,
// which -Wuninitialized reports where they are inlined (GCC bug 105593, fixed in GCC 13).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
namespace {

// The vector the kernel runs on: 16 floats of AVX-512 (32 registers: a 32 x 12 tile of C in 24),
// else 8 of AVX2 with FMA (16 registers: a 16 x 6 tile in 12, as BLIS's Haswell kernel holds).
// One tile template serves both; only these few operations differ.
#if defined(__AVX512F__)
struct Vec {
  using type = __m512;
  static constexpr int kLanes = 16, kWideCols = 12, kTallBlocks = 8;
  static type load(const float* p) { return _mm512_loadu_ps(p); }
  static void store(float* p, type v) { _mm512_storeu_ps(p, v); }
  static type zero() { return _mm512_setzero_ps(); }
  static type broadcast(float x) { return _mm512_set1_ps(x); }
  static type fmadd(type a, type b, type c) { return _mm512_fmadd_ps(a, b, c); }
  static type add(type a, type b) { return _mm512_add_ps(a, b); }
  static type max(type a, type b) { return _mm512_max_ps(a, b); }
  // x where gate > 0, else +0 (a NaN gate gives 0): what times_derivative's ReLU select gives.
  static type where_positive(type gate, type x) { return _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(gate, zero(), _CMP_GT_OQ), x); }
  // dst[j ldd + i] = src[i lds + j] for a 16 x 16 block: pairs interleaved within 128-bit lanes,
  // then quadruples, then the lanes themselves exchanged in two steps.
  static void transpose(const float* src, long lds, float* dst, long ldd) {
    type r[16], t[16], u[16];
    for (int i = 0; i < 16; ++i) r[i] = load(src + i * lds);
    for (int i = 0; i < 16; i += 2) {
      t[i] = _mm512_unpacklo_ps(r[i], r[i + 1]);
      t[i + 1] = _mm512_unpackhi_ps(r[i], r[i + 1]);
    }
    for (int g = 0; g < 16; g += 4) {  // u[g + q], lane L: rows g..g+3 at element 4 L + q
      u[g] = _mm512_shuffle_ps(t[g], t[g + 2], _MM_SHUFFLE(1, 0, 1, 0));
      u[g + 1] = _mm512_shuffle_ps(t[g], t[g + 2], _MM_SHUFFLE(3, 2, 3, 2));
      u[g + 2] = _mm512_shuffle_ps(t[g + 1], t[g + 3], _MM_SHUFFLE(1, 0, 1, 0));
      u[g + 3] = _mm512_shuffle_ps(t[g + 1], t[g + 3], _MM_SHUFFLE(3, 2, 3, 2));
    }
    for (int q = 0; q < 4; ++q) {
      const type x01 = _mm512_shuffle_f32x4(u[q], u[4 + q], _MM_SHUFFLE(1, 0, 1, 0));
      const type y01 = _mm512_shuffle_f32x4(u[q], u[4 + q], _MM_SHUFFLE(3, 2, 3, 2));
      const type x23 = _mm512_shuffle_f32x4(u[8 + q], u[12 + q], _MM_SHUFFLE(1, 0, 1, 0));
      const type y23 = _mm512_shuffle_f32x4(u[8 + q], u[12 + q], _MM_SHUFFLE(3, 2, 3, 2));
      store(dst + q * ldd, _mm512_shuffle_f32x4(x01, x23, _MM_SHUFFLE(2, 0, 2, 0)));
      store(dst + (4 + q) * ldd, _mm512_shuffle_f32x4(x01, x23, _MM_SHUFFLE(3, 1, 3, 1)));
      store(dst + (8 + q) * ldd, _mm512_shuffle_f32x4(y01, y23, _MM_SHUFFLE(2, 0, 2, 0)));
      store(dst + (12 + q) * ldd, _mm512_shuffle_f32x4(y01, y23, _MM_SHUFFLE(3, 1, 3, 1)));
    }
  }
};
#else
struct Vec {
  using type = __m256;
  static constexpr int kLanes = 8, kWideCols = 6, kTallBlocks = 4;
  static type load(const float* p) { return _mm256_loadu_ps(p); }
  static void store(float* p, type v) { _mm256_storeu_ps(p, v); }
  static type zero() { return _mm256_setzero_ps(); }
  static type broadcast(float x) { return _mm256_set1_ps(x); }
  static type fmadd(type a, type b, type c) { return _mm256_fmadd_ps(a, b, c); }
  static type add(type a, type b) { return _mm256_add_ps(a, b); }
  static type max(type a, type b) { return _mm256_max_ps(a, b); }
  static type where_positive(type gate, type x) { return _mm256_and_ps(x, _mm256_cmp_ps(gate, zero(), _CMP_GT_OQ)); }
};
#endif
constexpr int kTileRows = 2 * Vec::kLanes;  // two vectors of A's column per reduction step

// B(kk, j) of the product: b[kk + j ldb] (NN) or x[j + kk ldb] (NT, B = X^T).
template <bool kTransposed>
inline float b_at(const float* b, long ldb, int kk, int j) {
  return kTransposed ? b[j + kk * ldb] : b[kk + j * ldb];
}

// C(kBlocks kTileRows x kCols) (+)= A(kBlocks kTileRows x k) B(k x kCols) at the given corners,
// then (where given) + bias and ReLU on the registers before they are stored: the same operations,
// in the same order, as a separate pass over C, without reading C back. Every element is one chain
// of multiply-adds in k's order, whatever the tile's shape: a column gets the same bits in any tile.
template <int kBlocks, int kCols, bool kTransposed>
inline void tile(const float* a, long lda, const float* b, long ldb, float* c, long ldc, int k, bool accumulate,
                 const Epilogue& epilogue) {
  constexpr int h = Vec::kLanes, kVecs = kBlocks * kTileRows / h;
  typename Vec::type acc[kCols][kVecs];
  for (int j = 0; j < kCols; ++j)
    for (int v = 0; v < kVecs; ++v) acc[j][v] = accumulate ? Vec::load(c + j * ldc + v * h) : Vec::zero();
  for (int kk = 0; kk < k; ++kk) {
    typename Vec::type column[kVecs];
    for (int v = 0; v < kVecs; ++v) column[v] = Vec::load(a + kk * lda + v * h);
    for (int j = 0; j < kCols; ++j) {
      const typename Vec::type bj = Vec::broadcast(b_at<kTransposed>(b, ldb, kk, j));
      for (int v = 0; v < kVecs; ++v) acc[j][v] = Vec::fmadd(column[v], bj, acc[j][v]);
    }
  }
  if (epilogue.bias) {
    for (int v = 0; v < kVecs; ++v) {
      const typename Vec::type bias = Vec::load(epilogue.bias + v * h);
      for (int j = 0; j < kCols; ++j) acc[j][v] = Vec::add(acc[j][v], bias);
    }
  }
  if (epilogue.relu) {
    // max(0, x) with x second: where x is NaN the instruction returns its second operand, so a
    // NaN passes on (as Eigen's cwiseMax(0) and std::max(x, 0) pass it), and the finite-loss
    // check downstream still sees it. max(x, 0) would turn it into 0.
    const typename Vec::type zero = Vec::zero();
    for (int j = 0; j < kCols; ++j)
      for (int v = 0; v < kVecs; ++v) acc[j][v] = Vec::max(zero, acc[j][v]);
  }
  if (epilogue.gate) {
    for (int j = 0; j < kCols; ++j)
      for (int v = 0; v < kVecs; ++v)
        acc[j][v] = Vec::where_positive(Vec::load(epilogue.gate + j * epilogue.gate_ld + v * h), acc[j][v]);
  }
  for (int j = 0; j < kCols; ++j)
    for (int v = 0; v < kVecs; ++v) Vec::store(c + j * ldc + v * h, acc[j][v]);
}

// The epilogue of the tile whose corner is C(i, j): its bias moved down by i, its gate to (i, j).
Epilogue at(const Epilogue& e, int i, int j) {
  return Epilogue{e.bias ? e.bias + i : nullptr, e.relu, e.gate ? e.gate + i + j * e.gate_ld : nullptr, e.gate_ld};
}

// Where B's column j starts: B = X^T (NT) has it as X's row j.
template <bool kTransposed>
const float* column_of(const float* b, long ldb, int j) {
  return kTransposed ? b + j : b + j * ldb;
}

// How many of B's first n columns the row blocks take in tiles of kWideCols and 4: the rest (n
// mod 4 of them, all of a batch of one) go down the whole of C instead (whole_column).
int tiled_columns(int n) { return n / Vec::kWideCols * Vec::kWideCols + n % Vec::kWideCols / 4 * 4; }

// One row block of C: columns in tiles of kWideCols, then 4, then 1, over A's panel of kTileRows
// rows (it stays in L1 while B's columns stream past it).
template <bool kTransposed>
void row_block(const float* a, long lda, const float* b, long ldb, float* c, long ldc, int k, int n, bool accumulate,
               const Epilogue& rows) {
  constexpr int wide = Vec::kWideCols;
  int j = 0;
  for (; j + wide <= n; j += wide)
    tile<1, wide, kTransposed>(a, lda, column_of<kTransposed>(b, ldb, j), ldb, c + j * ldc, ldc, k, accumulate,
                               at(rows, 0, j));
  for (; j + 4 <= n; j += 4)
    tile<1, 4, kTransposed>(a, lda, column_of<kTransposed>(b, ldb, j), ldb, c + j * ldc, ldc, k, accumulate,
                            at(rows, 0, j));
  for (; j < n; ++j)
    tile<1, 1, kTransposed>(a, lda, column_of<kTransposed>(b, ldb, j), ldb, c + j * ldc, ldc, k, accumulate,
                            at(rows, 0, j));
}

// A single column through `blocks` (1..kBlocks) row blocks at once. A one-block tile of one column
// has only two independent chains of multiply-adds, so it waits on the FMA's latency (4 cycles)
// rather than on loading A; a tile of `blocks` blocks keeps 2 x blocks chains in flight.
template <int kBlocks, bool kTransposed>
void tall_column(int blocks, const float* a, long lda, const float* b, long ldb, float* c, int k, bool accumulate,
                 const Epilogue& rows) {
  if constexpr (kBlocks > 1) {
    if (blocks < kBlocks) return tall_column<kBlocks - 1, kTransposed>(blocks, a, lda, b, ldb, c, k, accumulate, rows);
  }
  tile<kBlocks, 1, kTransposed>(a, lda, b, ldb, c, 0, k, accumulate, rows);
}

// Column c(:, 0) (m rows) of a product, in the tallest tiles the registers hold (Vec::kTallBlocks:
// 16 of AVX-512's 32 registers, 8 of AVX2's 16).
template <bool kTransposed>
void whole_column(const float* a, long lda, const float* b, long ldb, float* c, int m, int k, bool accumulate,
                  const Epilogue& epilogue) {
  constexpr int tallest = Vec::kTallBlocks;
  for (int i = 0; i < m; i += tallest * kTileRows)
    tall_column<tallest, kTransposed>(std::min(tallest, (m - i) / kTileRows), a + i, lda, b, ldb, c + i, k, accumulate,
                                      at(epilogue, i, 0));
}

template <bool kTransposed>
void product(const float* a, long lda, const float* b, long ldb, float* c, long ldc, int m, int k, int n,
             bool accumulate, const Epilogue& epilogue = {}) {
  const int tiled = tiled_columns(n);
  for (int i = 0; i < m; i += kTileRows)
    row_block<kTransposed>(a + i, lda, b, ldb, c + i, ldc, k, tiled, accumulate, at(epilogue, i, 0));
  for (int j = tiled; j < n; ++j)
    whole_column<kTransposed>(a, lda, column_of<kTransposed>(b, ldb, j), ldb, c + j * ldc, m, k, accumulate,
                              at(epilogue, 0, j));
}

#if defined(SIGLAB_GEMM_TN)
// C = A^T B with A (k x m): A^T's rows are A's columns, strided in the tile's direction, so each row
// block's kTileRows columns of A are first copied into a panel laid out as a forward product's A
// (panel[kk * kTileRows + r] = A(kk, i + r)). The copy is 1/n of the block's multiply-adds; the
// buffer is per thread and only grows, so a warm update allocates nothing.
void product_tn(const float* a, long lda, const float* b, long ldb, float* c, long ldc, int m, int k, int n,
                const Epilogue& epilogue) {
  thread_local std::vector<float> panel;
  if (panel.size() < static_cast<std::size_t>(kTileRows) * static_cast<std::size_t>(k))
    panel.resize(static_cast<std::size_t>(kTileRows) * static_cast<std::size_t>(k));
  constexpr int h = Vec::kLanes;
  const int whole = k / h * h;  // the depth that whole h x h blocks cover; the rest one by one
  const Epilogue gate_only{nullptr, false, epilogue.gate, epilogue.gate_ld};
  for (int i = 0; i < m; i += kTileRows) {
    for (int r = 0; r < kTileRows; r += h)
      for (int kk = 0; kk < whole; kk += h)
        Vec::transpose(a + (i + r) * lda + kk, lda, panel.data() + static_cast<std::size_t>(kk) * kTileRows + r, kTileRows);
    for (int r = 0; r < kTileRows; ++r) {
      const float* column = a + (i + r) * lda;
      for (int kk = whole; kk < k; ++kk) panel[static_cast<std::size_t>(kk) * kTileRows + r] = column[kk];
    }
    row_block<false>(panel.data(), kTileRows, b, ldb, c + i, ldc, k, n, false, at(gate_only, i, 0));
  }
}
#endif

}  // namespace

int gemm_row_multiple() { return kTileRows; }
#else
int gemm_row_multiple() { return 0; }
#endif

#if defined(SIGLAB_GEMM_TN)
int gemm_tn_row_multiple() { return kTileRows; }
#else
int gemm_tn_row_multiple() { return 0; }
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

bool gemm_tn(ConstMatMap a, ConstMatMap b, MatMap c, const Epilogue& epilogue) {
#if defined(SIGLAB_GEMM_TN)
  if (c.rows() % kTileRows != 0 || a.cols() != c.rows() || a.rows() != b.rows() || b.cols() != c.cols()) return false;
  product_tn(a.data(), a.outerStride(), b.data(), b.outerStride(), c.data(), c.outerStride(),
             static_cast<int>(c.rows()), static_cast<int>(a.rows()), static_cast<int>(c.cols()), epilogue);
  return true;
#else
  (void)a, (void)b, (void)c, (void)epilogue;
  return false;
#endif
}

}  // namespace siglab::nn
