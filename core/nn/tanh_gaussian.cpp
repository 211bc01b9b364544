#include <siglab/nn/tanh_gaussian.hpp>

#include <cmath>
#include <stdexcept>

namespace siglab::nn {

namespace {
constexpr float kHalfLog2Pi = 0.918938533204672742f;
}

void TanhGaussian::sample(ConstMatMap head, sdk::Rng& rng) {
  const int A = static_cast<int>(head.rows() / 2), n = static_cast<int>(head.cols());
  eps_.resize(A, n);
  MatMap e = eps_.map();
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < A; ++i) e(i, j) = static_cast<float>(rng.normal());
  compute(head);
}

void TanhGaussian::sample_with(ConstMatMap head, ConstMatMap eps) {
  const int A = static_cast<int>(head.rows() / 2), n = static_cast<int>(head.cols());
  if (eps.rows() != A || eps.cols() != n) throw std::invalid_argument("TanhGaussian: noise shape");
  eps_.resize(A, n);
  eps_.map() = eps;
  compute(head);
}

void TanhGaussian::compute(ConstMatMap head) {
  if (head.rows() % 2 != 0) throw std::invalid_argument("TanhGaussian: head needs 2A rows");
  const int A = static_cast<int>(head.rows() / 2), n = static_cast<int>(head.cols());
  ls_.resize(A, n);
  std_.resize(A, n);
  a_.resize(A, n);
  logp_.resize(1, n);
  ls_.map() = head.bottomRows(A);
  const auto ls = ls_.map().array().cwiseMax(kLogStdMin).cwiseMin(kLogStdMax);
  std_.map() = ls.exp().matrix();
  const auto e = eps_.map().array();
  a_.map() = (head.topRows(A).array() + std_.map().array() * e).tanh().matrix();
  const auto a = a_.map().array();
  // Per-element terms, summed over the action dimension.
  const auto terms = -0.5f * e.square() - ls - kHalfLog2Pi - (1.0f - a.square() + kTanhEps).log();
  logp_.map() = terms.matrix().colwise().sum();
}

void TanhGaussian::backward(ConstMatMap d_action, ConstMatMap d_logp, MatMap d_head) const {
  const int A = a_.rows(), n = a_.cols();
  if (d_action.rows() != A || d_action.cols() != n || d_logp.rows() != 1 || d_logp.cols() != n ||
      d_head.rows() != 2 * A || d_head.cols() != n)
    throw std::invalid_argument("TanhGaussian::backward: shapes differ from the last sample");
  const auto a = a_.map().array();
  const auto one_minus_a2 = 1.0f - a.square();
  const auto dlp = d_logp.array().replicate(A, 1);
  // dL/du: through a = tanh(u) and through the -log(1 - a^2 + 1e-6) correction.
  const auto g_u = d_action.array() * one_minus_a2 + dlp * (2.0f * a * one_minus_a2 / (one_minus_a2 + kTanhEps));
  d_head.topRows(A) = g_u.matrix();
  // dL/dls = dL/du * s eps - dL/dlog_pi (the -ls term); zero where the clamp was active.
  const auto raw = ls_.map().array();
  const auto inside = (raw >= kLogStdMin && raw <= kLogStdMax);
  const auto g_ls = g_u * std_.map().array() * eps_.map().array() - dlp;
  d_head.bottomRows(A) = inside.select(g_ls, 0.0f).matrix();
}

void TanhGaussian::deterministic(ConstMatMap head, MatMap act) {
  const int A = static_cast<int>(head.rows() / 2);
  act = head.topRows(A).array().tanh().matrix();
}

}  // namespace siglab::nn
