// Monte Carlo returns of one finished episode (docs/architecture.md, "The algorithms, and what they share"): the last
// transition gets G_T = r_T if it was terminal, else r_T / (1 - gamma) (a timeout: the episode
// would have gone on paying about r_T forever); then backwards G_t = r_t + gamma * mask_t * G_{t+1}.
#pragma once

#include <cstddef>

namespace siglab::rl {

// rewards, masks: (n) in time order; out: (n). last_terminal: whether the episode truly ended.
void mc_returns(const float* rewards, const float* masks, size_t n, bool last_terminal, double gamma, float* out);

}  // namespace siglab::rl
