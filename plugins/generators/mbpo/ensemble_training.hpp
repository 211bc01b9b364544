// Training the ensemble the way official MBPO does (bnn.py `train`): inputs standardised by the
// training rows' own mean and std, one bootstrap resample of the training rows per member, epochs
// of shuffled minibatches, and after each epoch the holdout MSE of every member. Training stops
// once `patience` epochs in a row bring no member a relative improvement of `improvement` on its
// best holdout score (EarlyStopping); each member then gets back its best weights (as mbrl-lib and
// the PyTorch port do; the TF code keeps the last), and the elites are the members with the lowest
// best holdout scores.
#pragma once

#include "gaussian_ensemble.hpp"

#include <siglab/base/bytes.hpp>
#include <siglab/base/random.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace siglab::mbpo {

// Per-dimension mean and std of the training inputs; x_std = (x - mean) / std, and a dimension
// with std < 1e-12 keeps std 1 (official StandardScaler).
class InputScaler {
 public:
  // rows: n x dim, row-major.
  void fit(const float* rows, size_t n, int dim);
  // x (dim x n, column-major view of row-major rows) -> out (dim x n).
  void apply(const float* rows, size_t n, float* out) const;
  int dim() const { return int(mean_.size()); }
  std::span<const float> mean() const { return mean_; }
  std::span<const float> scale() const { return scale_; }
  void save(nn::ByteWriter& w) const;
  void load(nn::ByteReader& r);

 private:
  std::vector<float> mean_, scale_;
};

// Early stopping on holdout scores, member by member.
class EarlyStopping {
 public:
  EarlyStopping(int members, uint32_t patience, double improvement);
  // Scores of every member after an epoch. Returns the members whose score is their new best
  // (they improved by more than `improvement` relative to their best so far, or it is the first).
  std::vector<int> observe(std::span<const double> scores);
  // True once `patience` epochs in a row improved no member (official: epochs_since_update >
  // max_epochs_since_update, so patience 5 stops after the 6th epoch without one).
  bool stop() const { return since_update_ > patience_; }
  std::span<const double> best() const { return best_; }

 private:
  uint32_t patience_;
  double improvement_;
  std::vector<double> best_;
  uint32_t since_update_ = 0;
};

// The k members with the lowest scores, lowest first (ties: the lower index).
std::vector<int> pick_elites(std::span<const double> scores, int k);

struct TrainingOptions {
  uint32_t batch_size = 256;
  uint32_t patience = 5;
  double improvement = 0.01;
  uint32_t max_epochs = 0;  // 0: until early stopping
  int elites = 1;
};

struct TrainingResult {
  uint32_t epochs = 0;
  std::vector<double> holdout_mse;  // per member, its best (the weights it keeps)
  std::vector<int> elites;
  double train_nll = 0.0;  // mean NLL of the last epoch's minibatches
  double elite_mse = 0.0;  // mean holdout MSE of the elites
};

// One retrain. x: n x in and y: n x out row-major (raw units; the scaler is refitted here on the
// training rows); holdout rows likewise. With no holdout rows, training runs max_epochs (at least
// one) and every member scores 0.
TrainingResult train_ensemble(GaussianEnsemble& ensemble, InputScaler& scaler, std::span<const float> x,
                              std::span<const float> y, std::span<const float> holdout_x,
                              std::span<const float> holdout_y, const TrainingOptions& options, sdk::Rng& rng);

}  // namespace siglab::mbpo
