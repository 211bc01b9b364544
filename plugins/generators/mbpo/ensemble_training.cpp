#include "ensemble_training.hpp"

#include <siglab/nn/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace siglab::mbpo {

void InputScaler::fit(const float* rows, size_t n, int dim) {
  std::vector<double> sum(size_t(dim), 0.0), sq(size_t(dim), 0.0);
  for (size_t i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) sum[size_t(d)] += rows[i * size_t(dim) + size_t(d)];
  mean_.assign(size_t(dim), 0.0f);
  scale_.assign(size_t(dim), 1.0f);
  if (n == 0) return;
  for (int d = 0; d < dim; ++d) sum[size_t(d)] /= double(n);
  for (size_t i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) {
      const double e = rows[i * size_t(dim) + size_t(d)] - sum[size_t(d)];
      sq[size_t(d)] += e * e;
    }
  for (int d = 0; d < dim; ++d) {
    const double sd = std::sqrt(sq[size_t(d)] / double(n));
    mean_[size_t(d)] = float(sum[size_t(d)]);
    scale_[size_t(d)] = sd < 1e-12 ? 1.0f : float(sd);
  }
}

void InputScaler::apply(const float* rows, size_t n, float* out) const {
  const size_t dim = mean_.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t d = 0; d < dim; ++d) out[i * dim + d] = (rows[i * dim + d] - mean_[d]) / scale_[d];
}

void InputScaler::save(nn::ByteWriter& w) const {
  w.put<uint32_t>(uint32_t(mean_.size()));
  w.put_array(std::span<const float>(mean_));
  w.put_array(std::span<const float>(scale_));
}

void InputScaler::load(nn::ByteReader& r) {
  const uint32_t dim = r.get<uint32_t>();
  mean_.assign(dim, 0.0f);
  scale_.assign(dim, 1.0f);
  r.get_array(std::span<float>(mean_));
  r.get_array(std::span<float>(scale_));
}

EarlyStopping::EarlyStopping(int members, uint32_t patience, double improvement)
    : patience_(patience), improvement_(improvement), best_(size_t(members), std::numeric_limits<double>::infinity()) {}

std::vector<int> EarlyStopping::observe(std::span<const double> scores) {
  std::vector<int> improved;
  for (size_t m = 0; m < best_.size(); ++m) {
    const double best = best_[m], now = scores[m];
    if (std::isinf(best) || (best - now) / best > improvement_) {
      best_[m] = now;
      improved.push_back(int(m));
    }
  }
  since_update_ = improved.empty() ? since_update_ + 1 : 0;
  return improved;
}

std::vector<int> pick_elites(std::span<const double> scores, int k) {
  std::vector<int> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return scores[size_t(a)] < scores[size_t(b)]; });
  order.resize(size_t(std::clamp<int>(k, 0, int(order.size()))));
  return order;
}

TrainingResult train_ensemble(GaussianEnsemble& ensemble, InputScaler& scaler, std::span<const float> x,
                              std::span<const float> y, std::span<const float> holdout_x,
                              std::span<const float> holdout_y, const TrainingOptions& options, sdk::Rng& rng) {
  const int in = ensemble.in(), out = ensemble.out(), members = ensemble.members();
  const size_t n = x.size() / size_t(in), n_hold = holdout_x.size() / size_t(in);
  if (y.size() != n * size_t(out) || holdout_y.size() != n_hold * size_t(out))
    throw std::invalid_argument("train_ensemble: inputs and targets of different row counts");
  if (n == 0) throw std::invalid_argument("train_ensemble: no training rows");
  scaler.fit(x.data(), n, in);
  std::vector<float> xs(x.size()), hs(holdout_x.size());
  scaler.apply(x.data(), n, xs.data());
  scaler.apply(holdout_x.data(), n_hold, hs.data());
  const nn::ConstMatMap hold_in = nn::batch_view(hs.data(), in, int(n_hold));
  const nn::ConstMatMap hold_out = nn::batch_view(holdout_y.data(), out, int(n_hold));

  // One bootstrap resample per member, drawn once per retrain and reshuffled every epoch.
  std::vector<std::vector<uint32_t>> boot(static_cast<size_t>(members), std::vector<uint32_t>(n));
  for (auto& b : boot)
    for (auto& i : b) i = uint32_t(rng.below(n));
  const uint32_t batch = std::max<uint32_t>(1, std::min<uint32_t>(options.batch_size, uint32_t(n)));
  std::vector<std::vector<float>> bx(static_cast<size_t>(members)), by(static_cast<size_t>(members));
  std::vector<nn::ConstMatMap> xs_maps, ys_maps;

  TrainingResult result;
  EarlyStopping stopping(members, options.patience, options.improvement);
  std::vector<std::vector<float>> best_params(static_cast<size_t>(members));
  std::vector<double> scores(static_cast<size_t>(members), 0.0);
  const uint32_t cap = n_hold == 0 ? std::max<uint32_t>(1, options.max_epochs) : options.max_epochs;
  for (uint32_t epoch = 0; cap == 0 || epoch < cap; ++epoch) {
    for (auto& b : boot)
      for (size_t i = b.size(); i > 1; --i) std::swap(b[i - 1], b[rng.below(i)]);
    double nll_sum = 0.0;
    size_t steps = 0;
    for (size_t first = 0; first < n; first += batch) {
      const size_t rows = std::min<size_t>(batch, n - first);
      xs_maps.clear();
      ys_maps.clear();
      for (int m = 0; m < members; ++m) {
        auto& X = bx[size_t(m)];
        auto& Y = by[size_t(m)];
        X.resize(rows * size_t(in));
        Y.resize(rows * size_t(out));
        for (size_t k = 0; k < rows; ++k) {
          const size_t i = boot[size_t(m)][first + k];
          std::copy_n(&xs[i * size_t(in)], in, &X[k * size_t(in)]);
          std::copy_n(&y[i * size_t(out)], out, &Y[k * size_t(out)]);
        }
        xs_maps.push_back(nn::batch_view(X.data(), in, int(rows)));
        ys_maps.push_back(nn::batch_view(Y.data(), out, int(rows)));
      }
      double nll = 0.0;
      ensemble.train_step(xs_maps, ys_maps, &nll);
      nll_sum += nll;
      ++steps;
    }
    result.train_nll = nll_sum / double(std::max<size_t>(steps, 1));
    result.epochs = epoch + 1;
    if (n_hold == 0) continue;
    for (int m = 0; m < members; ++m) scores[size_t(m)] = ensemble.mse(m, hold_in, hold_out);
    for (int m : stopping.observe(scores)) {
      const auto p = ensemble.net(m).params();
      best_params[size_t(m)].assign(p.begin(), p.end());
    }
    if (stopping.stop()) break;
  }
  if (n_hold > 0) {
    for (int m = 0; m < members; ++m) {
      const auto& b = best_params[size_t(m)];
      std::copy(b.begin(), b.end(), ensemble.net(m).params().begin());
    }
    result.holdout_mse.assign(stopping.best().begin(), stopping.best().end());
  } else {
    result.holdout_mse.assign(size_t(members), 0.0);
  }
  result.elites = pick_elites(result.holdout_mse, options.elites);
  double s = 0.0;
  for (int e : result.elites) s += result.holdout_mse[size_t(e)];
  result.elite_mse = result.elites.empty() ? 0.0 : s / double(result.elites.size());
  return result;
}

}  // namespace siglab::mbpo
