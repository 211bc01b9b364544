#include "conservative_penalty.hpp"

#include <cmath>
#include <stdexcept>

namespace siglab::algorithms {

double conservative_penalty(nn::QFunction& q, nn::QWorkspace& ws, const PenaltyInput& in, float weight,
                            float temperature, nn::Tensor& dq) {
  const int n = in.n, k = 3 * in.samples, cols = (k + 1) * n;
  if (in.obs.cols() != cols || in.act.cols() != cols || in.offset.cols() != k * n || !(temperature > 0))
    throw std::invalid_argument("conservative_penalty: input shapes");
  const nn::ConstMatMap values = q.forward(ws, in.obs, in.act);
  dq.resize(1, cols);
  nn::MatMap d = dq.map();
  const double inv_n = 1.0 / n;
  double lse_sum = 0.0, data_sum = 0.0;
  for (int i = 0; i < n; ++i) {
    // A stable logsumexp of v/T over the 3N values of state i; its gradient is their softmax.
    // d holds v/T, then exp(v/T - top), then the gradient.
    double top = -INFINITY;
    for (int j = 0; j < k; ++j) {
      const int c = j * n + i;
      d(0, c) = (values(0, c) + in.offset(0, c)) / temperature;
      top = std::max(top, double(d(0, c)));
    }
    double total = 0.0;
    for (int j = 0; j < k; ++j) {
      const int c = j * n + i;
      d(0, c) = static_cast<float>(std::exp(d(0, c) - top));
      total += d(0, c);
    }
    lse_sum += temperature * (top + std::log(total));
    const double scale = weight * inv_n / total;
    for (int j = 0; j < k; ++j) d(0, j * n + i) = static_cast<float>(d(0, j * n + i) * scale);
    data_sum += values(0, k * n + i);
    d(0, k * n + i) = static_cast<float>(-weight * inv_n);
  }
  q.backward_params(ws, dq.cmap(), nn::GradMode::accumulate);
  return weight * (lse_sum - data_sum) * inv_n;
}

}  // namespace siglab::algorithms
