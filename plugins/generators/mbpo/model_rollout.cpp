#include "model_rollout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace siglab::mbpo {

bool ModelRollout::terminal(float r) const {
  const auto& levels = task_.reward_levels;
  if (levels.empty()) return false;
  size_t best = 0;
  for (size_t i = 1; i < levels.size(); ++i)
    if (std::fabs(r - levels[i]) < std::fabs(r - levels[best])) best = i;
  return best < task_.level_terminal.size() && task_.level_terminal[best] != 0;
}

bool ModelRollout::keep_state(float* s, bool* clipped) const {
  const bool bounded = task_.obs_low.size() == size_t(task_.obs_dim) && task_.obs_high.size() == size_t(task_.obs_dim);
  *clipped = false;
  for (int d = 0; d < task_.obs_dim; ++d) {
    if (!std::isfinite(s[d])) return false;
    if (!bounded) continue;
    const float lo = task_.obs_low[size_t(d)], hi = task_.obs_high[size_t(d)];
    if (s[d] >= lo && s[d] <= hi) continue;
    if (!task_.clip_to_bounds) return false;
    s[d] = std::clamp(s[d], lo, hi);
    *clipped = true;
  }
  return true;
}

void ModelRollout::run(GaussianEnsemble& ensemble, const InputScaler& scaler, const std::vector<int>& elites,
                       const float* starts, uint32_t n, uint32_t length, bool deterministic, float max_disagreement,
                       const ActFn& act, const AppendFn& append, sdk::Rng& rng, RolloutStats& stats) {
  const int od = task_.obs_dim, ad = task_.act_dim, in = od + ad, out = od + 1;
  if (stats.alive.size() < length) {
    stats.alive.resize(length, 0);
    stats.disagreement_sum.resize(length, 0.0);
  }
  stats.starts += n;
  if (n == 0 || length == 0 || elites.empty()) return;
  const size_t rows = size_t(n) * length;
  obs_.resize(rows * od);
  next_obs_.resize(rows * od);
  act_.resize(rows * ad);
  reward_.resize(rows);
  mask_.resize(rows);
  steps_.assign(n, 0);
  alive_.resize(n);
  for (uint32_t i = 0; i < n; ++i) alive_[i] = i;
  cur_.assign(starts, starts + size_t(n) * od);
  const size_t E = elites.size();
  means_.resize(E);
  logvars_.resize(E);
  std::vector<float> state(static_cast<size_t>(od)), next(static_cast<size_t>(od));
  std::vector<uint32_t> still;

  for (uint32_t h = 0; h < length && !alive_.empty(); ++h) {
    const uint32_t m = uint32_t(alive_.size());
    // The alive rows' states, side by side, then the policy's actions for them.
    inputs_.resize(size_t(m) * in);
    std::vector<float>& s = states_;
    s.resize(size_t(m) * od);
    for (uint32_t k = 0; k < m; ++k) std::copy_n(&cur_[size_t(alive_[k]) * od], od, &s[size_t(k) * od]);
    cur_act_.resize(size_t(m) * ad);
    act(s.data(), m, cur_act_.data());
    for (uint32_t k = 0; k < m; ++k) {
      std::copy_n(&s[size_t(k) * od], od, &inputs_[size_t(k) * in]);
      std::copy_n(&cur_act_[size_t(k) * ad], ad, &inputs_[size_t(k) * in + od]);
    }
    scaled_.resize(inputs_.size());
    scaler.apply(inputs_.data(), m, scaled_.data());
    const nn::ConstMatMap X = nn::batch_view(scaled_.data(), in, int(m));
    for (size_t e = 0; e < E; ++e) {
      means_[e].resize(out, int(m));
      logvars_[e].resize(out, int(m));
      ensemble.predict(elites[e], X, means_[e].map(), logvars_[e].map());
    }
    still.clear();
    for (uint32_t k = 0; k < m; ++k) {
      const uint32_t i = alive_[k];
      const size_t e = E == 1 ? 0 : size_t(rng.below(E));
      const nn::ConstMatMap mu = means_[e].cmap(), lv = logvars_[e].cmap();
      std::copy_n(&s[size_t(k) * od], od, state.data());
      float r = 0.0f;
      for (int d = 0; d < out; ++d) {
        const float noise = deterministic ? 0.0f : float(std::exp(0.5 * double(lv(d, k))) * rng.normal());
        const float yd = mu(d, k) + noise;
        if (d < od) next[size_t(d)] = state[size_t(d)] + yd;
        else r = yd;
      }
      double spread = 0.0;
      if (E > 1) {
        for (int d = 0; d < od; ++d) {
          double sum = 0.0, sq = 0.0;
          for (size_t j = 0; j < E; ++j) {
            const double v = means_[j].cmap()(d, k);
            sum += v;
            sq += v * v;
          }
          const double mean = sum / double(E);
          spread += std::sqrt(std::max(0.0, sq / double(E) - mean * mean));
        }
        spread /= double(od);
      }
      stats.disagreement_sum[h] += spread;
      ++stats.alive[h];
      bool clipped = false;
      if (!std::isfinite(r) || !keep_state(next.data(), &clipped)) {
        ++stats.cut_invalid;
        continue;
      }
      if (max_disagreement > 0.0f && spread > max_disagreement) {
        ++stats.cut_disagreement;
        continue;
      }
      const size_t row = size_t(i) * length + h;
      const bool done = terminal(r);
      std::copy_n(state.data(), od, &obs_[row * od]);
      std::copy_n(&cur_act_[size_t(k) * ad], ad, &act_[row * ad]);
      std::copy_n(next.data(), od, &next_obs_[row * od]);
      reward_[row] = r;
      mask_[row] = done ? 0.0f : 1.0f;
      ++steps_[i];
      ++stats.transitions;
      stats.clipped += clipped;
      if (done) {
        ++stats.terminal;
        continue;
      }
      std::copy_n(next.data(), od, &cur_[size_t(i) * od]);
      still.push_back(i);
    }
    alive_.swap(still);
  }
  for (uint32_t i = 0; i < n; ++i) {
    if (steps_[i] == 0) continue;
    const size_t row = size_t(i) * length;
    append(TrajectoryOut{&obs_[row * od], &act_[row * ad], &reward_[row], &next_obs_[row * od], &mask_[row], steps_[i]});
  }
}

}  // namespace siglab::mbpo
