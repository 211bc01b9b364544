#include <siglab/nn/twin_critic.hpp>

#include <siglab/nn/checkpoint.hpp>
#include <siglab/nn/param_ops.hpp>

namespace siglab::nn {

namespace {
// The columns Eigen's matrix-product kernel takes at once (its nr for float); see min_grad_own_columns.
constexpr std::size_t kEigenPanel = 4;
}  // namespace

TwinCritic::TwinCritic(int obs_dim, int act_dim, const std::vector<int>& hidden, Init init, float lr, sdk::Rng& rng) {
  for (int i = 0; i < 2; ++i) {
    critics_[i] = QFunction(obs_dim, act_dim, hidden);
    critics_[i].net().init(init, rng);
    targets_[i] = critics_[i];
    opts_[i] = Adam(critics_[i].net().params().size(), AdamOptions{lr});
  }
}

ConstMatMap TwinCritic::target_min(ConstMatMap obs, ConstMatMap act) {
  critics_[0].concatenate(obs, act, input_);
  const ConstMatMap q1 = targets_[0].forward_input(target_ws_[0], input_.cmap());
  const ConstMatMap q2 = targets_[1].forward_input(target_ws_[1], input_.cmap());
  value_.resize(1, static_cast<int>(obs.cols()));
  value_.map() = q1.cwiseMin(q2);
  return value_.cmap();
}

TwinCritic::Loss TwinCritic::mse(ConstMatMap obs, ConstMatMap act, ConstMatMap y) {
  const int n = static_cast<int>(obs.cols());
  dq_.resize(1, n);
  double loss = 0.0, q_sum = 0.0;
  critics_[0].concatenate(obs, act, input_);
  for (int i = 0; i < 2; ++i) {
    const ConstMatMap q = critics_[i].forward_input(ws_[i], input_.cmap());
    MatMap dq = dq_.map();
    dq = q - y;
    loss += static_cast<double>(dq.squaredNorm()) / n;
    q_sum += static_cast<double>(q.sum());
    dq *= 2.0f / static_cast<float>(n);  // d/dq of mean (q - y)^2
    critics_[i].backward_params(ws_[i], dq_.cmap(), GradMode::overwrite);
  }
  return {loss, q_sum / (2.0 * n)};
}

void TwinCritic::step(float max_grad_norm) {
  if (max_grad_norm > 0) clip_grad_norm({critics_[0].net().grads(), critics_[1].net().grads()}, max_grad_norm);
  for (int i = 0; i < 2; ++i) opts_[i].step(critics_[i].net().params(), critics_[i].net().grads());
}

void TwinCritic::soft_update(float tau) {
  for (int i = 0; i < 2; ++i) nn::soft_update(targets_[i].net().params(), critics_[i].net().params(), tau);
}

ConstMatMap TwinCritic::action_grad(ConstMatMap obs, ConstMatMap act, float weight, Reduce reduce, double* q_sum) {
  const int n = static_cast<int>(obs.cols());
  d_action_.resize(critics_[0].act_dim(), n);
  dq_.resize(1, n);
  critics_[0].concatenate(obs, act, input_);
  const ConstMatMap q1 = critics_[0].forward_input(ws_[0], input_.cmap());
  if (reduce == Reduce::first) {
    if (q_sum) *q_sum = static_cast<double>(q1.cast<double>().sum());
    dq_.map().setConstant(weight);
    d_action_.map() = critics_[0].backward_action(ws_[0], dq_.cmap());
    return d_action_.cmap();
  }
  const ConstMatMap q2 = critics_[1].forward_input(ws_[1], input_.cmap());
  if (q_sum) *q_sum = static_cast<double>(q1.cwiseMin(q2).cast<double>().sum());
  // dL/dq_i = weight where Q_i is the minimum (Q_1 on ties), 0 elsewhere.
  if (n % static_cast<int>(kEigenPanel) != 0) min_grad_whole_batch(q1, q2, weight);
  else min_grad_own_columns(q1, q2, weight);
  return d_action_.cmap();
}

void TwinCritic::min_grad_whole_batch(ConstMatMap q1, ConstMatMap q2, float weight) {
  const auto q1_min = (q1.array() <= q2.array()).cast<float>();
  dq_.map() = (weight * q1_min).matrix();
  d_action_.map() = critics_[0].backward_action(ws_[0], dq_.cmap());
  dq_.map() = (weight * (1.0f - q1_min)).matrix();
  d_action_.map() += critics_[1].backward_action(ws_[1], dq_.cmap());
}

// A column's gradient through the critic that is not its minimum is exactly +0, so each critic
// backpropagates only its own columns: half the work, and the bits of min_grad_whole_batch's sum
// (x + 0.0f below turns a -0 into the +0 that sum gave). Eigen computes the input layer's product
// in panels of kEigenPanel columns and a column past the last panel in another order, so each
// critic's columns are padded to whole panels (repeating its last one), as the batch's are; a
// batch that is not whole panels goes to min_grad_whole_batch.
void TwinCritic::min_grad_own_columns(ConstMatMap q1, ConstMatMap q2, float weight) {
  const int n = static_cast<int>(q1.cols());
  if (picked_capacity_ < n) {  // once per batch size, so that a warm update allocates nothing
    for (int i = 0; i < 2; ++i) {
      picked_[std::size_t(i)].reserve(std::size_t(n));  // padded, a critic's columns stay <= n
      critics_[i].net().reserve(picked_ws_[i].mlp, n);
      picked_input_[i].resize(critics_[i].net().in(), n);
      picked_ws_[i].d_input.resize(critics_[i].net().in(), n);
    }
    picked_capacity_ = n;
  }
  for (auto& p : picked_) p.clear();
  for (int j = 0; j < n; ++j) picked_[q1(0, j) <= q2(0, j) ? 0 : 1].push_back(j);
  MatMap out = d_action_.map();
  for (int i = 0; i < 2; ++i) {
    std::vector<int>& columns = picked_[std::size_t(i)];
    const std::size_t own = columns.size();
    if (own == 0) continue;
    while (columns.size() % kEigenPanel != 0) columns.push_back(columns.back());
    critics_[i].net().select_columns(ws_[i].mlp, columns, picked_input_[i], picked_ws_[i].mlp);
    dq_.resize(1, static_cast<int>(columns.size()));
    dq_.map().setConstant(weight);
    const ConstMatMap d = critics_[i].backward_action(picked_ws_[i], dq_.cmap());
    for (std::size_t c = 0; c < own; ++c) out.col(columns[c]) = d.col(Eigen::Index(c)).array() + 0.0f;
  }
}

void TwinCritic::save_networks(ByteWriter& w) const {
  for (int i = 0; i < 2; ++i) {
    save_params(w, critics_[i].net());
    save_params(w, targets_[i].net());
  }
}

void TwinCritic::load_networks(ByteReader& r) {
  for (int i = 0; i < 2; ++i) {
    load_params(r, critics_[i].net());
    load_params(r, targets_[i].net());
  }
}

void TwinCritic::save_optimisers(ByteWriter& w) const {
  for (int i = 0; i < 2; ++i) save_adam(w, opts_[i]);
}

void TwinCritic::load_optimisers(ByteReader& r) {
  for (int i = 0; i < 2; ++i) load_adam(r, opts_[i]);
}

}  // namespace siglab::nn
