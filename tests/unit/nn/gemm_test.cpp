// The layers' product kernel (siglab/nn/gemm.hpp; AVX-512 or AVX2, whichever the build targets)
// against Eigen's products, for W X, G X^T and W^T G: every column tail (tiles of 12 or 6, then 4,
// then lone columns down the whole of C), reductions of 1 to 300, strided operands, overwrite and accumulate. Where the kernel declines (rows not a multiple
// of its tile's, or a build with neither ISA) it must say so and leave the destination alone,
// since the layers then fall back to Eigen on the same memory.
#include <siglab/nn/activation.hpp>
#include <siglab/nn/gemm.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace siglab;

namespace {

// What this build's kernel takes: rows a multiple of 32 (AVX-512) or 16 (AVX2), or nothing.
const int kRowMultiple = nn::gemm_row_multiple();
const bool kKernelBuilt = kRowMultiple > 0;
bool kernel_takes(int rows) { return kKernelBuilt && rows % kRowMultiple == 0; }
// The input gradient's panels: AVX-512 builds only.
bool tn_takes(int rows) { return nn::gemm_tn_row_multiple() > 0 && rows % nn::gemm_tn_row_multiple() == 0; }

// A column-major matrix with `pad` spare rows per column, so the kernel must honour the stride.
struct Strided {
  int rows, cols, ld;
  std::vector<float> data;
  Strided(int r, int c, int pad, std::mt19937& rng) : rows(r), cols(c), ld(r + pad), data(std::size_t(ld) * c) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (float& x : data) x = u(rng);
  }
  nn::MatMap map() { return nn::map_of(data.data(), rows, cols, ld); }
  nn::ConstMatMap cmap() const { return nn::map_of(static_cast<const float*>(data.data()), rows, cols, ld); }
};

// Largest |x - y| relative to the size a k-term float sum can round to.
void check_close(const Eigen::MatrixXf& expected, nn::ConstMatMap got, int k) {
  const float tolerance = 1e-6f * static_cast<float>(k + 1) * 4.0f;
  for (int j = 0; j < expected.cols(); ++j)
    for (int i = 0; i < expected.rows(); ++i) REQUIRE(got(i, j) == Approx(expected(i, j)).margin(tolerance));
}

}  // namespace

TEST_CASE("the kernel is built where the target has AVX-512, or AVX2 with FMA", "[nn][gemm]") {
#if defined(__AVX512F__)
  CHECK(kRowMultiple == 32);
  CHECK(nn::gemm_tn_row_multiple() == 32);
#elif defined(__AVX2__) && defined(__FMA__)
  CHECK(kRowMultiple == 16);
  CHECK(nn::gemm_tn_row_multiple() == 0);
#else
  CHECK(kRowMultiple == 0);
  CHECK(nn::gemm_tn_row_multiple() == 0);
#endif
}

TEST_CASE("gemm_nn computes C = A B and C += A B like Eigen", "[nn][gemm]") {
  std::mt19937 rng(7);
  // 128 and 160 rows: four and five row blocks of AVX-512 tiles (eight and ten of AVX2); 288: a
  // lone column's tallest tile (8 blocks of AVX-512, 4 of AVX2) and what is left below it.
  for (int m : {16, 32, 48, 64, 96, 128, 160, 288})
    for (int k : {1, 2, 7, 64, 300})
      for (int n : {1, 3, 4, 5, 11, 12, 13, 16, 17, 29, 256}) {
        for (bool accumulate : {false, true}) {
          INFO("m " << m << " k " << k << " n " << n << " accumulate " << accumulate);
          Strided a(m, k, 5, rng), b(k, n, 3, rng), c(m, n, 9, rng);
          Eigen::MatrixXf expected = accumulate ? Eigen::MatrixXf(c.cmap()) : Eigen::MatrixXf::Zero(m, n);
          expected.noalias() += a.cmap() * b.cmap();
          const std::vector<float> padding_before = c.data;
          REQUIRE(nn::gemm_nn(a.cmap(), b.cmap(), c.map(), accumulate) == kernel_takes(m));
          if (!kernel_takes(m)) continue;
          check_close(expected, c.cmap(), k);
          // The rows between a column's end and the next column's start are not written.
          for (int j = 0; j < n; ++j)
            for (int i = m; i < c.ld; ++i) REQUIRE(c.data[std::size_t(j) * c.ld + i] == padding_before[std::size_t(j) * c.ld + i]);
        }
      }
}

TEST_CASE("gemm_nt computes C = A X^T and C += A X^T like Eigen", "[nn][gemm]") {
  std::mt19937 rng(11);
  for (int m : {16, 32, 64, 288})
    for (int k : {1, 3, 256})
      for (int n : {1, 2, 4, 7, 12, 25, 64}) {
        for (bool accumulate : {false, true}) {
          INFO("m " << m << " k " << k << " n " << n << " accumulate " << accumulate);
          Strided a(m, k, 2, rng), x(n, k, 6, rng), c(m, n, 4, rng);
          Eigen::MatrixXf expected = accumulate ? Eigen::MatrixXf(c.cmap()) : Eigen::MatrixXf::Zero(m, n);
          expected.noalias() += a.cmap() * x.cmap().transpose();
          REQUIRE(nn::gemm_nt(a.cmap(), x.cmap(), c.map(), accumulate) == kernel_takes(m));
          if (kernel_takes(m)) check_close(expected, c.cmap(), k);
        }
      }
}

TEST_CASE("gemm_tn computes C = A^T B like Eigen, on strided operands, panel after panel", "[nn][gemm]") {
  std::mt19937 rng(13);
  // m up to 96: three panels, each copied over the one before.
  for (int m : {16, 32, 48, 64, 96})
    for (int k : {1, 2, 7, 64, 300})
      for (int n : {1, 4, 5, 12, 13, 29, 256}) {
        INFO("m " << m << " k " << k << " n " << n);
        Strided a(k, m, 3, rng), b(k, n, 5, rng), c(m, n, 7, rng);
        const Eigen::MatrixXf expected = a.cmap().transpose() * b.cmap();
        const std::vector<float> before = c.data;
        REQUIRE(nn::gemm_tn(a.cmap(), b.cmap(), c.map()) == tn_takes(m));
        if (!tn_takes(m)) {
          CHECK(c.data == before);
          continue;
        }
        check_close(expected, c.cmap(), k);
        for (int j = 0; j < n; ++j)
          for (int i = m; i < c.ld; ++i) REQUIRE(c.data[std::size_t(j) * c.ld + i] == before[std::size_t(j) * c.ld + i]);
      }
}

TEST_CASE("gemm_nn's epilogue adds the bias and applies ReLU exactly as a separate pass would", "[nn][gemm]") {
  std::mt19937 rng(5);
  for (int m : {16, 32, 64})
    for (int n : {1, 7, 12, 256})
      for (bool relu : {false, true}) {
        INFO("m " << m << " n " << n << " relu " << relu);
        Strided a(m, 19, 3, rng), b(19, n, 1, rng), c(m, n, 2, rng), plain(m, n, 2, rng);
        std::vector<float> bias(static_cast<std::size_t>(m));
        std::uniform_real_distribution<float> u(-1.0f, 1.0f);
        for (float& x : bias) x = u(rng);
        const Eigen::Map<const Eigen::VectorXf> b_vec(bias.data(), m);
        REQUIRE(nn::gemm_nn(a.cmap(), b.cmap(), c.map(), false, nn::Epilogue{bias.data(), relu}) == kernel_takes(m));
        if (!kernel_takes(m)) continue;
        // The same kernel without an epilogue, then the pass the layers ran before it was fused.
        REQUIRE(nn::gemm_nn(a.cmap(), b.cmap(), plain.map(), false));
        Eigen::MatrixXf expected = Eigen::MatrixXf(plain.cmap()).colwise() + b_vec;
        if (relu) expected = expected.cwiseMax(0.0f);
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < m; ++i) REQUIRE(c.cmap()(i, j) == expected(i, j));  // bit for bit
        if (relu) CHECK((Eigen::MatrixXf(c.cmap()).array() >= 0.0f).all());
      }
}

TEST_CASE("a column alone gets the bits it gets among four, bias and ReLU included", "[nn][gemm]") {
  // Acting and imagination run batches of one; their products must sum as a batch's would.
  if (!kKernelBuilt) return;
  std::mt19937 rng(17);
  for (int m : {32, 128, 160, 256}) {
    INFO("m " << m);
    Strided a(m, 300, 3, rng), b(300, 4, 2, rng), four(m, 4, 1, rng);
    std::vector<float> bias(static_cast<std::size_t>(m));
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (float& x : bias) x = u(rng);
    const nn::Epilogue epilogue{bias.data(), true};
    REQUIRE(nn::gemm_nn(a.cmap(), b.cmap(), four.map(), false, epilogue));
    for (int j = 0; j < 4; ++j) {
      Strided one(m, 1, 0, rng);
      const nn::ConstMatMap column = nn::map_of(static_cast<const float*>(b.data.data()) + std::size_t(j) * b.ld, 300, 1, b.ld);
      REQUIRE(nn::gemm_nn(a.cmap(), column, one.map(), false, epilogue));
      for (int i = 0; i < m; ++i) REQUIRE(one.cmap()(i, 0) == four.cmap()(i, j));  // bit for bit
    }
  }
}

TEST_CASE("the columns past the tiles of four get the bits a tile of four gives them, in W X and G X^T", "[nn][gemm]") {
  // A batch's last n mod 4 columns (all of a batch of one) run down the whole of C in tiles of
  // up to 8 row blocks; every element must still be the one chain of multiply-adds a tile of
  // four computes, overwritten or accumulated. 288 rows: a tallest tile and one block more.
  if (!kKernelBuilt) return;
  std::mt19937 rng(19);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int m : {32, 64, 96, 160, 256, 288})
    for (int n : {1, 2, 3, 5, 7})
      for (bool accumulate : {false, true}) {
        INFO("m " << m << " n " << n << " accumulate " << accumulate);
        const int k = 70;
        Strided a(m, k, 3, rng), b(k, 8, 2, rng), start(m, 8, 1, rng);
        std::vector<float> bias(static_cast<std::size_t>(m));
        for (float& x : bias) x = u(rng);
        // The reference: columns 0-3 and 4-7 each in one tile of four.
        Strided reference = start;
        for (int j : {0, 4}) {
          const nn::ConstMatMap four = nn::map_of(static_cast<const float*>(b.data.data()) + std::size_t(j) * b.ld, k, 4, b.ld);
          nn::MatMap out = nn::map_of(reference.data.data() + std::size_t(j) * reference.ld, m, 4, reference.ld);
          REQUIRE(nn::gemm_nn(a.cmap(), four, out, accumulate, accumulate ? nn::Epilogue{} : nn::Epilogue{bias.data(), true}));
        }
        Strided got = start;
        const nn::ConstMatMap first_n = nn::map_of(static_cast<const float*>(b.data.data()), k, n, b.ld);
        REQUIRE(nn::gemm_nn(a.cmap(), first_n, nn::map_of(got.data.data(), m, n, got.ld), accumulate,
                            accumulate ? nn::Epilogue{} : nn::Epilogue{bias.data(), true}));
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < m; ++i) REQUIRE(got.cmap()(i, j) == reference.cmap()(i, j));  // bit for bit

        // G X^T: X = B^T, stored (n x k) as a weight gradient's input is.
        Strided x(8, k, 5, rng), reference_nt = start, got_nt = start;
        for (int j : {0, 4}) {
          const nn::ConstMatMap rows = nn::map_of(static_cast<const float*>(x.data.data()) + j, 4, k, x.ld);
          REQUIRE(nn::gemm_nt(a.cmap(), rows, nn::map_of(reference_nt.data.data() + std::size_t(j) * reference_nt.ld, m, 4, reference_nt.ld), accumulate));
        }
        const nn::ConstMatMap first_rows = nn::map_of(static_cast<const float*>(x.data.data()), n, k, x.ld);
        REQUIRE(nn::gemm_nt(a.cmap(), first_rows, nn::map_of(got_nt.data.data(), m, n, got_nt.ld), accumulate));
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < m; ++i) REQUIRE(got_nt.cmap()(i, j) == reference_nt.cmap()(i, j));
      }
}

TEST_CASE("gemm_tn's gate applies ReLU's derivative exactly as times_derivative would", "[nn][gemm]") {
  // The input gradient of a layer after a ReLU: dX = W^T G, then zeroed where the ReLU's output is
  // not > 0 (zero, negative, or NaN), in the product's epilogue instead of a second pass.
  std::mt19937 rng(23);
  for (int m : {32, 64, 96})
    for (int n : {1, 3, 12, 13, 256}) {
      INFO("m " << m << " n " << n);
      const int k = 40;
      Strided a(k, m, 3, rng), b(k, n, 5, rng), gate(m, n, 9, rng), c(m, n, 7, rng), plain(m, n, 7, rng);
      for (std::size_t i = 0; i < gate.data.size(); ++i) {
        if (i % 5 == 0) gate.data[i] = 0.0f;  // ReLU's zeros; about half the rest are negative
        if (i % 17 == 3) gate.data[i] = std::numeric_limits<float>::quiet_NaN();
      }
      const nn::Epilogue gated{nullptr, false, gate.data.data(), gate.ld};
      REQUIRE(nn::gemm_tn(a.cmap(), b.cmap(), c.map(), gated) == tn_takes(m));
      if (!tn_takes(m)) continue;
      REQUIRE(nn::gemm_tn(a.cmap(), b.cmap(), plain.map()));
      nn::times_derivative(plain.map(), gate.cmap(), nn::Activation::relu);
      int zeros = 0;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < m; ++i) {
          REQUIRE(std::signbit(c.cmap()(i, j)) == std::signbit(plain.cmap()(i, j)));
          REQUIRE(c.cmap()(i, j) == plain.cmap()(i, j));  // bit for bit
          zeros += c.cmap()(i, j) == 0.0f;
        }
      CHECK(zeros > 0);
      CHECK(zeros < m * n);
    }
}

TEST_CASE("gemm_nn's ReLU passes a NaN on instead of clamping it to 0", "[nn][gemm]") {
  if (!kKernelBuilt) return;
  std::mt19937 rng(9);
  Strided a(32, 4, 0, rng), b(4, 12, 0, rng), c(32, 12, 0, rng);
  b.data[5] = std::numeric_limits<float>::infinity();  // column 1: inf times weights of both signs
  std::vector<float> bias(32, 0.0f);
  REQUIRE(nn::gemm_nn(a.cmap(), b.cmap(), c.map(), false, nn::Epilogue{bias.data(), true}));
  // Row i of column 1 is +inf, -inf -> 0, or NaN; the finite-loss checks need the non-finite ones kept.
  int non_finite = 0;
  for (int i = 0; i < 32; ++i) non_finite += !std::isfinite(c.cmap()(i, 1));
  CHECK(non_finite > 0);
  b.data[5] = std::numeric_limits<float>::quiet_NaN();
  REQUIRE(nn::gemm_nn(a.cmap(), b.cmap(), c.map(), false, nn::Epilogue{bias.data(), true}));
  for (int i = 0; i < 32; ++i) CHECK(std::isnan(c.cmap()(i, 1)));
}

TEST_CASE("the kernel declines shapes it does not take and leaves C alone", "[nn][gemm]") {
  std::mt19937 rng(3);
  SECTION("rows not a multiple of the tile's") {
    for (int m : {1, 2, 8, 14, 24, 31, 33, 40, 48, 80}) {
      if (kernel_takes(m)) continue;  // 48 and 80 are AVX2's (multiples of 16), not AVX-512's
      Strided a(m, 8, 0, rng), b(8, 12, 0, rng), c(m, 12, 0, rng), x(12, 8, 0, rng);
      const std::vector<float> before = c.data;
      CHECK_FALSE(nn::gemm_nn(a.cmap(), b.cmap(), c.map(), false));
      CHECK_FALSE(nn::gemm_nt(a.cmap(), x.cmap(), c.map(), true));
      Strided w(8, m, 0, rng);
      CHECK_FALSE(nn::gemm_tn(w.cmap(), b.cmap(), c.map()));
      CHECK(c.data == before);
    }
  }
  SECTION("operands whose sizes do not chain") {
    Strided a(32, 8, 0, rng), b(9, 12, 0, rng), c(32, 12, 0, rng), x(12, 9, 0, rng);
    const std::vector<float> before = c.data;
    CHECK_FALSE(nn::gemm_nn(a.cmap(), b.cmap(), c.map(), false));
    CHECK_FALSE(nn::gemm_nt(a.cmap(), x.cmap(), c.map(), false));
    CHECK_FALSE(nn::gemm_tn(b.cmap(), b.cmap(), c.map()));  // b^T is 12 x 9 against C's 32 x 12
    CHECK(c.data == before);
  }
}
