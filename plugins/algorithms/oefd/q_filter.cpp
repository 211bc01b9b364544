#include "q_filter.hpp"

namespace siglab::algorithms {

void q_filter(nn::ConstMatMap q_demo, nn::ConstMatMap q_policy, nn::MatMap filter) {
  filter = (q_demo.array() > q_policy.array()).cast<float>().matrix();
}

BcLoss filtered_bc_loss(nn::ConstMatMap pi, nn::ConstMatMap demo_action, nn::ConstMatMap filter, float weight,
                        nn::MatMap d_pi) {
  const int m = static_cast<int>(pi.cols());
  double kept = 0.0, loss = 0.0;
  for (int j = 0; j < m; ++j) kept += filter(0, j);
  if (kept == 0.0) {
    d_pi.setZero();
    return {0.0, 0};
  }
  for (int j = 0; j < m; ++j) {
    const float f = filter(0, j);
    loss += f * static_cast<double>((pi.col(j) - demo_action.col(j)).squaredNorm());
    d_pi.col(j) = (weight * 2.0f * f / static_cast<float>(kept)) * (pi.col(j) - demo_action.col(j));
  }
  return {loss / kept, static_cast<int>(kept)};
}

}  // namespace siglab::algorithms
