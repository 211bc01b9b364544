#include <siglab/rl/mc_returns.hpp>

namespace siglab::rl {

void mc_returns(const float* rewards, const float* masks, size_t n, bool last_terminal, double gamma, float* out) {
  if (n == 0) return;
  double g = last_terminal ? rewards[n - 1] : rewards[n - 1] / (1.0 - gamma);
  out[n - 1] = static_cast<float>(g);
  for (size_t i = n - 1; i-- > 0;) {
    g = rewards[i] + gamma * masks[i] * g;
    out[i] = static_cast<float>(g);
  }
}

}  // namespace siglab::rl
