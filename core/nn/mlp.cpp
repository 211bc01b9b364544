#include <siglab/nn/mlp.hpp>

#include <siglab/nn/init.hpp>

#include <algorithm>
#include <stdexcept>

namespace siglab::nn {

Mlp::Mlp(const MlpSpec& spec) : spec_(spec) {
  if (spec.in <= 0 || spec.out <= 0) throw std::invalid_argument("Mlp: input and output sizes must be > 0");
  std::size_t offset = 0;
  int in = spec.in;
  for (std::size_t l = 0; l <= spec.hidden.size(); ++l) {
    const bool last = l == spec.hidden.size();
    const int out = last ? spec.out : spec.hidden[l];
    if (out <= 0) throw std::invalid_argument("Mlp: hidden widths must be > 0");
    layers_.emplace_back(in, out, last ? spec.out_act : spec.hidden_act, offset);
    offset += layers_.back().size();
    in = out;
  }
  params_.assign(offset, 0.0f);
  grads_.assign(offset, 0.0f);
}

void Mlp::init(Init kind, sdk::Rng& rng) {
  std::fill(params_.begin(), params_.end(), 0.0f);
  for (const Dense& layer : layers_) {
    if (kind == Init::pytorch_default) init_pytorch_default(layer, params_.data(), rng);
    else init_xavier_uniform(layer, params_.data(), rng);
  }
}

void Mlp::zero_grad() { std::fill(grads_.begin(), grads_.end(), 0.0f); }

std::size_t Mlp::parameter_count() const {
  std::size_t n = 0;
  for (const Dense& l : layers_) n += static_cast<std::size_t>(l.out) * (l.in + 1);
  return n;
}

std::size_t Mlp::macs_per_sample() const {
  std::size_t n = 0;
  for (const Dense& l : layers_) n += static_cast<std::size_t>(l.out) * l.in;
  return n;
}

void Mlp::prepare(MlpWorkspace& ws, int n) const {
  ws.out.resize(layers_.size());
  ws.grad.resize(layers_.size());
  ws.pre.resize(layers_.size());
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    ws.out[l].resize(layers_[l].out, n);
    ws.grad[l].resize(layers_[l].out, n);
    if (needs_pre_activation(layers_[l].act)) ws.pre[l].resize(layers_[l].out, n);
  }
  ws.n = n;
}

ConstMatMap Mlp::forward(MlpWorkspace& ws, ConstMatMap x) const {
  if (x.rows() != spec_.in) throw std::invalid_argument("Mlp::forward: input has the wrong number of rows");
  const int n = static_cast<int>(x.cols());
  prepare(ws, n);
  ws.x = x.data();
  ws.x_ld = static_cast<int>(x.outerStride());
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const Tensor* prev = l == 0 ? nullptr : &ws.out[l - 1];
    const ConstMatMap input = prev ? prev->map() : x;
    if (needs_pre_activation(layers_[l].act)) {
      layers_[l].affine(params_.data(), input, ws.pre[l].map());
      ws.out[l].map() = ws.pre[l].cmap();
      silu_in_place(ws.out[l].map());
    } else {
      layers_[l].forward(params_.data(), input, ws.out[l].map());
    }
  }
  return static_cast<const Tensor&>(ws.out.back()).map();
}

void Mlp::select_columns(const MlpWorkspace& ws, std::span<const int> columns, Tensor& input,
                         MlpWorkspace& picked) const {
  const int k = static_cast<int>(columns.size());
  auto copy_columns = [&](const float* from, int from_ld, int rows, Tensor& to) {
    to.resize(rows, k);
    for (int c = 0; c < k; ++c)
      std::copy_n(from + std::size_t(columns[std::size_t(c)]) * std::size_t(from_ld), rows,
                  to.data() + std::size_t(c) * std::size_t(to.ld()));
  };
  prepare(picked, k);
  copy_columns(ws.x, ws.x_ld, spec_.in, input);
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    copy_columns(ws.out[l].data(), ws.out[l].ld(), layers_[l].out, picked.out[l]);
    if (needs_pre_activation(layers_[l].act)) copy_columns(ws.pre[l].data(), ws.pre[l].ld(), layers_[l].out, picked.pre[l]);
  }
  picked.x = input.data();
  picked.x_ld = input.ld();
}

void Mlp::derivative(MlpWorkspace& ws, std::size_t l) const {
  if (needs_pre_activation(layers_[l].act)) times_silu_derivative(ws.grad[l].map(), ws.pre[l].cmap());
  else times_derivative(ws.grad[l].map(), ws.out[l].cmap(), layers_[l].act);
}

void Mlp::backward(MlpWorkspace& ws, ConstMatMap dy, GradMode mode, MatMap* dx) {
  const std::size_t last = layers_.size() - 1;
  if (dy.rows() != spec_.out || dy.cols() != ws.n)
    throw std::invalid_argument("Mlp::backward: dy does not match the last forward");
  if (dx && (dx->rows() != spec_.in || dx->cols() != ws.n))
    throw std::invalid_argument("Mlp::backward: dx has the wrong shape");
  const ConstMatMap x = map_of(ws.x, spec_.in, ws.n, ws.x_ld);
  // An identity output layer's gradient is dy itself: no copy.
  const bool dy_as_is = layers_[last].act == Activation::identity;
  if (!dy_as_is) {
    ws.grad[last].map() = dy;
    derivative(ws, last);
  }
  for (std::size_t l = last + 1; l-- > 0;) {
    const ConstMatMap input = l == 0 ? x : ws.out[l - 1].cmap();
    const ConstMatMap g = l == last && dy_as_is ? dy : ws.grad[l].cmap();
    if (l > 0) {
      // A ReLU before this layer: its derivative goes into the input-gradient product.
      MatMap prev_grad = ws.grad[l - 1].map();
      const ConstMatMap prev_out = ws.out[l - 1].cmap();
      const bool relu_before = layers_[l - 1].act == Activation::relu;
      layers_[l].backward(params_.data(), input, g, grads_.data(), mode, &prev_grad, relu_before ? &prev_out : nullptr);
      if (!relu_before) derivative(ws, l - 1);
    } else {
      layers_[l].backward(params_.data(), input, g, grads_.data(), mode, dx);
    }
  }
}

}  // namespace siglab::nn
