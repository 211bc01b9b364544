#include "reward_model.hpp"

#include <siglab/sdk/types.hpp>

#include <algorithm>
#include <cmath>

namespace siglab::sig {

namespace {
// The largest class weight: a level seen once in a million labels must not swamp every step.
constexpr double kMaxWeight = 1000.0;
constexpr double kSmoothing = 0.01;
}  // namespace

RewardModel::RewardModel(const RimOptions& options, int in_dim, sdk::Rng& rng) : options_(options) {
  int out = 1;
  if (options.kind == RimKind::levels) {
    if (options.levels.size() < 2)
      throw sdk::Error(SIGLAB_E_BAD_CONFIG,
                       "sig: rim = \"levels\" needs a task that declares at least two reward levels (this one "
                       "declares " + std::to_string(options.levels.size()) + "); use rim = \"l1\"");
    out = int(options.levels.size());
    probs_.resize(options.levels.size());
  }
  counts_.assign(options.levels.size(), 0.0);
  net_ = nn::Mlp(nn::MlpSpec{in_dim, options.hidden, out, nn::Activation::relu, nn::Activation::identity});
  net_.init(nn::Init::pytorch_default, rng);
  opt_ = nn::Adam(net_.params().size(), nn::AdamOptions{options.lr});
}

int RewardModel::label_of(float reward) const {
  if (options_.levels.empty()) return -1;
  int best = 0;
  for (size_t k = 1; k < options_.levels.size(); ++k)
    if (std::abs(reward - options_.levels[k]) < std::abs(reward - options_.levels[size_t(best)])) best = int(k);
  return best;
}

void RewardModel::observe_labels(const float* reward, int n) {
  if (options_.levels.empty()) return;
  for (int j = 0; j < n; ++j) counts_[size_t(label_of(reward[j]))] += 1.0;
}

double RewardModel::weight(int label) const {
  if (options_.weights == RimWeights::none) return 1.0;
  double total = 0.0;
  int seen = 0;
  for (double c : counts_) {
    total += c;
    seen += c > 0.0;
  }
  const double c = counts_[size_t(label)];
  // Balanced: total / (levels seen x count), so each seen level carries the same total weight; the
  // count is smoothed by 1% of the total, so that the first few collisions of a run do not weigh
  // hundreds of times a step and flip the classifier to them everywhere (measured: L_R went from 1
  // to 18 in the first 2,000 timesteps of an SM + SIG Navigation run without it).
  const double w = c > 0.0 ? std::min(kMaxWeight, total / (double(seen) * (c + kSmoothing * total))) : 1.0;
  return options_.weights == RimWeights::sqrt ? std::sqrt(w) : w;
}

RimLoss RewardModel::compute(nn::ConstMatMap x, const float* reward, int n, bool gradients) {
  RimLoss L;
  const nn::ConstMatMap y = net_.forward(ws_, x);
  const int k_out = net_.out();
  d_out_.resize(k_out, n);
  const float inv_n = 1.0f / float(n);
  for (int j = 0; j < n; ++j) {
    float* d = d_out_.data() + size_t(j) * d_out_.ld();
    if (options_.kind == RimKind::l1) {
      const double e = double(y(0, j)) - double(reward[j]);
      L.l_r += std::abs(e);
      d[0] = e > 0 ? inv_n : (e < 0 ? -inv_n : 0.0f);
      continue;
    }
    // Softmax with the maximum subtracted; cross-entropy of the true level, class-weighted.
    const float top = y.col(j).maxCoeff();
    double z = 0.0;
    int argmax = 0;
    for (int k = 0; k < k_out; ++k) {
      probs_[size_t(k)] = std::exp(y(k, j) - top);
      z += probs_[size_t(k)];
      if (y(k, j) > y(argmax, j)) argmax = k;
    }
    const int label = label_of(reward[j]);
    const double w = weight(label);
    L.objective += -w * (double(y(label, j) - top) - std::log(z));
    L.l_r += std::abs(double(reward[j]) - double(options_.levels[size_t(argmax)]));
    for (int k = 0; k < k_out; ++k) {
      const double p = probs_[size_t(k)] / z;
      d[k] = float(w * (p - (k == label ? 1.0 : 0.0))) * inv_n;
    }
  }
  L.l_r /= n;
  L.objective = options_.kind == RimKind::l1 ? L.l_r : L.objective / n;
  if (gradients) net_.backward(ws_, d_out_.cmap(), nn::GradMode::overwrite, nullptr);
  return L;
}

void RewardModel::predict(nn::ConstMatMap x, int n, float* out) {
  const nn::ConstMatMap y = net_.forward(ws_, x);
  const int k_out = net_.out();
  for (int j = 0; j < n; ++j) {
    float* o = out + size_t(j) * k_out;
    if (options_.kind == RimKind::l1) {
      o[0] = y(0, j);
      continue;
    }
    const float top = y.col(j).maxCoeff();
    float z = 0.0f;
    for (int k = 0; k < k_out; ++k) z += (o[k] = std::exp(y(k, j) - top));
    for (int k = 0; k < k_out; ++k) o[k] /= z;
  }
}

void RewardModel::step() { opt_.step(net_.params(), net_.grads()); }

void RewardModel::save(nn::ByteWriter& w) {
  nn::save_params(w, net_);
  nn::save_adam(w, opt_);
  w.put_array(std::span<const double>(counts_));
}

void RewardModel::load(nn::ByteReader& r) {
  nn::load_params(r, net_);
  nn::load_adam(r, opt_);
  r.get_array(std::span<double>(counts_));
}

}  // namespace siglab::sig
