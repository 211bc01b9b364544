// siglab nn: the products of the layers' forward pass (Y = W X), weight gradient (dW = G X^T) and
// input gradient (dX = W^T G) on a hand-written kernel, where Eigen's general one reaches 55-70% of
// the core's FMA peak (docs/performance.md). Operands are used in place, column-major with their
// strides: a layer's W is already laid out for the forward product, so nothing is packed there.
// The kernel holds a tile of C in registers and runs the whole reduction over it: each step loads
// two vectors of A's column and broadcasts a row of B. With AVX-512 the tile is 32 x 12 (24 of 32
// registers), with AVX2 and FMA 16 x 6 (12 of 16). The last n mod 4 columns (all of a batch of one:
// acting, imagination) go down the whole of C in tiles of up to 256 rows (64 with AVX2), whose 16
// (8) independent chains of multiply-adds hide the FMA's latency that a 32-row tile of one column
// waits on; every element is summed in the same order in any tile, so a column gets the same bits
// alone as in a batch. It handles outputs whose row count is a multiple of the tile's rows
// (gemm_row_multiple(); every hidden width here); anything else, or a build with neither ISA
// (SIGLAB_NATIVE=OFF), is left to Eigen: the functions then return false and do nothing. For the input gradient A = W^T, whose columns are strided, so each row block of
// it is first copied into a panel by 16 x 16 transposes in registers; that one runs with AVX-512
// only (with AVX2 the transposes cost what the tiles gain: docs/performance.md).
#pragma once

#include <siglab/nn/matrix.hpp>

namespace siglab::nn {

// What a product does to its tile before storing it: add a bias (m floats, one per row; none when
// null), then ReLU (the forward product); or keep C only where `gate` (a matrix of C's shape, with
// its own leading dimension) is > 0 and write 0 elsewhere: ReLU's derivative through the layer's
// output, applied to the input gradient. Either way C costs no second sweep.
struct Epilogue {
  const float* bias = nullptr;
  bool relu = false;
  const float* gate = nullptr;
  long gate_ld = 0;
};

// The row count the kernel takes a multiple of in this build: 32 (AVX-512), 16 (AVX2 and FMA),
// or 0 where it is not built and every product goes to Eigen.
int gemm_row_multiple();

// c = a b (or c += a b), then the epilogue: a (m x k), b (k x n), c (m x n).
bool gemm_nn(ConstMatMap a, ConstMatMap b, MatMap c, bool accumulate, const Epilogue& epilogue = {});
// c = a x^T (or c += a x^T): a (m x k), x (n x k), c (m x n).
bool gemm_nt(ConstMatMap a, ConstMatMap x, MatMap c, bool accumulate);
// The row count gemm_tn takes a multiple of: 32 with AVX-512, else 0 (Eigen computes W^T G).
int gemm_tn_row_multiple();
// c = a^T b, then the epilogue (its gate; a bias is not applied): a (k x m), b (k x n), c (m x n);
// the input gradient dX = W^T G. a's columns are copied into the kernel's row panels first (A^T's
// rows are strided the other way).
bool gemm_tn(ConstMatMap a, ConstMatMap b, MatMap c, const Epilogue& epilogue = {});

}  // namespace siglab::nn
