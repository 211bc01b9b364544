// siglab nn: the float32 matrix storage every network works on.
//
// Layout: column-major, one column per sample (features x batch). A row-major batch from the ABI
// (n x dim) is then already a (dim x n) matrix in memory, so observations need no transpose.
//
// Columns start every `ld` floats, with ld padded (see padded_ld): Eigen's GEMM reads panels of
// columns, and with ld = 256 floats (1 KiB) every fourth column maps to the same L1 cache sets.
// Measured on the target EPYC: 256x256x256 at 64 GFLOP/s with ld 256 and page-aligned operands,
// 87 GFLOP/s with ld 272 (bench/nn, docs/performance.md).
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace siglab::nn {

using MatMap = Eigen::Map<Eigen::MatrixXf, Eigen::Unaligned, Eigen::OuterStride<>>;
using ConstMatMap = Eigen::Map<const Eigen::MatrixXf, Eigen::Unaligned, Eigen::OuterStride<>>;
using AlignedFloats = std::vector<float, Eigen::aligned_allocator<float>>;

// Leading dimension for a matrix of `rows` rows: tiny matrices stay dense; others round up to a
// cache line (16 floats) and skip multiples of 64 floats, the strides that alias in L1.
inline int padded_ld(int rows) {
  if (rows <= 8) return rows;
  int ld = (rows + 15) / 16 * 16;
  if (ld % 64 == 0) ld += 16;
  return ld;
}

inline MatMap map_of(float* data, int rows, int cols, int ld) {
  return MatMap(data, rows, cols, Eigen::OuterStride<>(ld));
}
inline ConstMatMap map_of(const float* data, int rows, int cols, int ld) {
  return ConstMatMap(data, rows, cols, Eigen::OuterStride<>(ld));
}
// A read-only view of a writable map (Eigen does not convert Map<T> to Map<const T> implicitly).
inline ConstMatMap as_const(const MatMap& m) {
  return map_of(static_cast<const float*>(m.data()), static_cast<int>(m.rows()), static_cast<int>(m.cols()),
                static_cast<int>(m.outerStride()));
}
// A dense row-major (n x dim) ABI buffer seen as a (dim x n) matrix.
inline ConstMatMap batch_view(const float* data, int dim, int n) { return map_of(data, dim, n, dim); }

// An owned (rows x cols) workspace matrix with a padded leading dimension. Resizing to fewer or
// equally many columns never allocates, so workspaces sized once for the batch are reused by
// every update (and a later act() with one observation does not shrink them).
class Tensor {
 public:
  Tensor() = default;
  Tensor(int rows, int cols) { resize(rows, cols); }

  void resize(int rows, int cols) {
    const int ld = padded_ld(rows);
    const std::size_t need = static_cast<std::size_t>(ld) * static_cast<std::size_t>(cols);
    if (ld != ld_ || need > data_.size()) {
      data_.assign(need, 0.0f);
    }
    rows_ = rows;
    cols_ = cols;
    ld_ = ld;
  }

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int ld() const { return ld_; }
  float* data() { return data_.data(); }
  const float* data() const { return data_.data(); }
  MatMap map() { return map_of(data_.data(), rows_, cols_, ld_); }
  ConstMatMap map() const { return map_of(data_.data(), rows_, cols_, ld_); }
  ConstMatMap cmap() const { return map(); }

 private:
  AlignedFloats data_;
  int rows_ = 0, cols_ = 0, ld_ = 0;
};

}  // namespace siglab::nn
