// siglab nn: a multilayer perceptron with one flat parameter vector and one flat gradient vector.
//
// forward() leaves in a workspace everything backward() needs (the input view and each layer's
// output), so a network can serve several batches at once (acting, target, training) each with its
// own workspace. backward() gives parameter gradients and, when asked, input gradients: the actor
// loss flows through the critic, a model loss through another network.
#pragma once

#include <siglab/nn/dense.hpp>
#include <siglab/nn/matrix.hpp>

#include <siglab/base/random.hpp>

#include <span>
#include <vector>

namespace siglab::nn {

struct MlpSpec {
  int in = 0;                         // input features
  std::vector<int> hidden;            // hidden widths, e.g. {256, 256}
  int out = 0;                        // output features
  Activation hidden_act = Activation::relu;
  Activation out_act = Activation::identity;
};

enum class Init { pytorch_default, xavier_uniform };

// Per-use scratch of one Mlp: layer outputs and gradients for up to `capacity` columns. Grows on
// demand, never shrinks, so reuse makes every later call allocation-free.
struct MlpWorkspace {
  std::vector<Tensor> out;   // (width_l x n) output of layer l after its activation
  std::vector<Tensor> grad;  // (width_l x n) dL/d(pre-activation) of layer l
  std::vector<Tensor> pre;   // (width_l x n) pre-activation of layer l, kept only for SiLU layers
  const float* x = nullptr;  // the forward input, which must stay unchanged until backward
  int x_ld = 0;
  int n = 0;
};

class Mlp {
 public:
  Mlp() = default;
  explicit Mlp(const MlpSpec& spec);

  const MlpSpec& spec() const { return spec_; }
  int in() const { return spec_.in; }
  int out() const { return spec_.out; }
  const std::vector<Dense>& layers() const { return layers_; }

  // Fills every parameter (padding stays 0).
  void init(Init kind, sdk::Rng& rng);

  // Returns the (out x n) output, a view into ws valid until ws is used again.
  ConstMatMap forward(MlpWorkspace& ws, ConstMatMap x) const;
  // dy (out x n): dL/d(output) of ws's last forward. Writes or adds parameter gradients per mode
  // and, when dx is given, the (in x n) input gradient. ws's gradient buffers are overwritten.
  void backward(MlpWorkspace& ws, ConstMatMap dy, GradMode mode, MatMap* dx);
  // picked <- the given columns of ws's last forward, its input copied into `input` (which must
  // then stay unchanged until picked's backward), so that a backward can run on those columns
  // alone. The products treat columns apart, so each column's gradients get the same bits.
  void select_columns(const MlpWorkspace& ws, std::span<const int> columns, Tensor& input, MlpWorkspace& picked) const;
  // Sizes ws's buffers for n columns, so that later uses of up to n columns allocate nothing.
  void reserve(MlpWorkspace& ws, int n) const { prepare(ws, n); }

  // The flat vectors, for optimisers, target updates, clipping and save/load.
  std::span<float> params() { return params_; }
  std::span<const float> params() const { return params_; }
  std::span<float> grads() { return grads_; }
  std::span<const float> grads() const { return grads_; }
  void zero_grad();
  // Parameters a PyTorch model of the same shape has (the flat vector also holds padding).
  std::size_t parameter_count() const;
  // Multiply-adds of one forward pass for one sample (2x this is its FLOPs).
  std::size_t macs_per_sample() const;

 private:
  void prepare(MlpWorkspace& ws, int n) const;
  // ws.grad[l] <- ws.grad[l] * act_l'(.) (from the output, or the kept pre-activation for SiLU).
  void derivative(MlpWorkspace& ws, std::size_t l) const;

  MlpSpec spec_;
  std::vector<Dense> layers_;
  AlignedFloats params_, grads_;
};

}  // namespace siglab::nn
