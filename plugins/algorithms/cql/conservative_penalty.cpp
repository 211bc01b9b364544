#include "conservative_penalty.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace siglab::algorithms {

double conservative_penalty(nn::QFunction& q, PenaltyScratch& s, const PenaltyInput& in, float weight,
                            float temperature) {
  const int n = in.n, k = 3 * in.samples, cols = (k + 1) * n;
  if (in.obs.cols() != cols || in.act.cols() != cols || in.offset.cols() != k * n || !(temperature > 0) ||
      in.chunk_states < 1)
    throw std::invalid_argument("conservative_penalty: input shapes");
  const double inv_n = 1.0 / n;
  double lse_sum = 0.0, data_sum = 0.0;
  for (int first = 0; first < n; first += in.chunk_states) {
    // The chunk's m states: column j m + i holds input column j n + first + i (j = k: the data).
    const int m = std::min(in.chunk_states, n - first), chunk_cols = (k + 1) * m;
    s.obs.resize(static_cast<int>(in.obs.rows()), chunk_cols);
    s.act.resize(static_cast<int>(in.act.rows()), chunk_cols);
    for (int j = 0; j <= k; ++j) {
      s.obs.map().middleCols(j * m, m) = in.obs.middleCols(j * n + first, m);
      s.act.map().middleCols(j * m, m) = in.act.middleCols(j * n + first, m);
    }
    const nn::ConstMatMap values = q.forward(s.ws, s.obs.cmap(), s.act.cmap());
    s.dq.resize(1, chunk_cols);
    nn::MatMap d = s.dq.map();
    for (int i = 0; i < m; ++i) {
      // A stable logsumexp of v/T over the 3N values of state first + i; its gradient is their
      // softmax. d holds v/T, then exp(v/T - top), then the gradient.
      double top = -INFINITY;
      for (int j = 0; j < k; ++j) {
        const int c = j * m + i;
        d(0, c) = (values(0, c) + in.offset(0, j * n + first + i)) / temperature;
        top = std::max(top, double(d(0, c)));
      }
      double total = 0.0;
      for (int j = 0; j < k; ++j) {
        const int c = j * m + i;
        d(0, c) = static_cast<float>(std::exp(d(0, c) - top));
        total += d(0, c);
      }
      lse_sum += temperature * (top + std::log(total));
      const double scale = weight * inv_n / total;
      for (int j = 0; j < k; ++j) d(0, j * m + i) = static_cast<float>(d(0, j * m + i) * scale);
      data_sum += values(0, k * m + i);
      d(0, k * m + i) = static_cast<float>(-weight * inv_n);
    }
    q.backward_params(s.ws, s.dq.cmap(), nn::GradMode::accumulate);
  }
  return weight * (lse_sum - data_sum) * inv_n;
}

}  // namespace siglab::algorithms
