// RIM, SSG's reward model h(s'), in one of two forms (config key `rim`):
//   l1      the paper's: one output r_hat, trained with L_R = |r - h(s')|. On a sparse task the
//           L1 fit sits at the median level (-1), so the filter of eq. 8 never labels an imagined
//           step as goal or collision (docs/results.md measured it).
//   levels  a classifier over the task's declared reward levels: K logits, softmax, trained with
//           class-weighted cross-entropy (balanced weights from the label counts seen so far, so a
//           level that is 2% of the data weighs as much as the common one). Its reported L_R is the
//           same quantity as the paper's, |r - level of the top class|, so L_ssg, eps and tau keep
//           their meaning; the cross-entropy is what its gradient follows (`objective`).
// Inputs are the standardised next states (in x n, column per sample); Ssg owns the standardiser.
#pragma once

#include <siglab/nn/adam.hpp>
#include <siglab/nn/checkpoint.hpp>
#include <siglab/nn/mlp.hpp>

#include <cstdint>
#include <vector>

namespace siglab::sig {

enum class RimKind { l1, levels };
// Class weights of the levels classifier's cross-entropy, from the label counts seen so far:
// balanced w_k = total / (levels seen x count_k), capped at 1000; sqrt its square root; none 1.
// Measured on 2%-rare synthetic data (docs/results.md): balanced recalls both rare levels (>= 0.98
// at confidence 0.9) at the cost of precision; sqrt and none recall fewer of them.
enum class RimWeights { balanced, sqrt, none };

struct RimOptions {
  RimKind kind = RimKind::l1;
  std::vector<float> levels;  // the task's reward levels (levels: required, at least 2)
  std::vector<int> hidden{256, 256};
  float lr = 3e-4f;
  RimWeights weights = RimWeights::balanced;  // levels: class weights of the cross-entropy
};

struct RimLoss {
  double l_r = 0.0;        // mean |r - r_hat| (levels: r_hat = the top class's level)
  double objective = 0.0;  // what the gradient is of: L_R (l1) or the weighted cross-entropy (levels)
};

class RewardModel {
 public:
  RewardModel() = default;
  RewardModel(const RimOptions& options, int in_dim, sdk::Rng& rng);

  RimKind kind() const { return options_.kind; }
  // Values predict() writes per sample: 1 (l1) or the number of levels (probabilities).
  int outputs() const { return net_.out(); }
  // Index of the level a real reward is (the nearest one); -1 on a task without levels.
  int label_of(float reward) const;

  // Counts the labels of a training batch (the class weights of levels; kept for l1 too).
  void observe_labels(const float* reward, int n);
  // Losses on (x, reward) with the current weights; parameter gradients overwritten if asked.
  RimLoss compute(nn::ConstMatMap x, const float* reward, int n, bool gradients);
  // (n x outputs()) row-major: r_hat (l1) or the level probabilities (levels).
  void predict(nn::ConstMatMap x, int n, float* out);
  void step();  // one Adam step on the gradients of the last compute(.., true)

  nn::Mlp& net() { return net_; }
  const std::vector<double>& label_counts() const { return counts_; }

  void save(nn::ByteWriter& w);
  void load(nn::ByteReader& r);

 private:
  double weight(int label) const;

  RimOptions options_;
  nn::Mlp net_;
  nn::Adam opt_;
  nn::MlpWorkspace ws_;
  nn::Tensor d_out_;
  std::vector<double> counts_;  // (levels) training labels seen per level
  std::vector<float> probs_;    // (levels) one sample's softmax
};

}  // namespace siglab::sig
