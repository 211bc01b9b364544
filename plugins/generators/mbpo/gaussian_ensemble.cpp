#include "gaussian_ensemble.hpp"

#include <siglab/nn/checkpoint.hpp>

#include <cmath>
#include <stdexcept>

namespace siglab::mbpo {
namespace {

double softplus(double z) { return z > 0 ? z + std::log1p(std::exp(-z)) : std::log1p(std::exp(z)); }
double sigmoid(double z) { return 1.0 / (1.0 + std::exp(-z)); }

}  // namespace

GaussianEnsemble::GaussianEnsemble(const EnsembleOptions& options, sdk::Rng& rng) : options_(options) {
  if (options.in <= 0 || options.out <= 0 || options.members <= 0)
    throw std::invalid_argument("GaussianEnsemble: in, out and members must be > 0");
  if (options.weight_decay.size() != options.hidden.size() + 1)
    throw std::invalid_argument("GaussianEnsemble: one weight decay per Linear layer");
  for (int m = 0; m < options.members; ++m) {
    nets_.emplace_back(nn::MlpSpec{options.in, options.hidden, 2 * options.out, nn::Activation::silu, nn::Activation::identity});
    // Official MBPO draws weights from a truncated normal of std 1 / (2 sqrt(in)); Xavier-uniform
    // (std sqrt(2 / (in + out))), already in nn, is within a factor of two of it at these widths.
    nets_.back().init(nn::Init::xavier_uniform, rng);
    adams_.emplace_back(nets_.back().params().size(), nn::AdamOptions{options.lr, 0.9f, 0.999f, 1e-8f});
  }
  bounds_.assign(size_t(2 * options.out), 0.0f);
  for (int d = 0; d < options.out; ++d) {
    bounds_[size_t(d)] = options.max_logvar_init;
    bounds_[size_t(options.out + d)] = options.min_logvar_init;
  }
  bound_grads_.assign(bounds_.size(), 0.0f);
  bound_adam_ = nn::Adam(bounds_.size(), nn::AdamOptions{options.lr, 0.9f, 0.999f, 1e-8f});
}

void GaussianEnsemble::predict(int m, nn::ConstMatMap x, nn::MatMap mean, nn::MatMap logvar) {
  const nn::ConstMatMap y = nets_[size_t(m)].forward(ws_, x);
  const int D = options_.out;
  for (Eigen::Index j = 0; j < y.cols(); ++j)
    for (int d = 0; d < D; ++d) {
      const double hi = bounds_[size_t(d)], lo = bounds_[size_t(D + d)];
      double lv = hi - softplus(hi - y(D + d, j));
      lv = lo + softplus(lv - lo);
      mean(d, j) = y(d, j);
      logvar(d, j) = float(lv);
    }
}

double GaussianEnsemble::member_nll(int m, nn::ConstMatMap x, nn::ConstMatMap target, double scale) {
  nn::Mlp& net = nets_[size_t(m)];
  const nn::ConstMatMap y = net.forward(ws_, x);
  const int D = options_.out;
  const Eigen::Index n = y.cols();
  dy_.resize(2 * D, int(n));
  nn::MatMap dy = dy_.map();
  const double w = 1.0 / (double(n) * D);  // the mean over rows and dims
  double sum = 0.0;
  for (Eigen::Index j = 0; j < n; ++j)
    for (int d = 0; d < D; ++d) {
      const double hi = bounds_[size_t(d)], lo = bounds_[size_t(D + d)];
      const double raw = y(D + d, j);
      const double lv1 = hi - softplus(hi - raw);
      const double lv = lo + softplus(lv1 - lo);
      const double err = double(y(d, j)) - target(d, j);
      const double inv_var = std::exp(-lv);
      sum += err * err * inv_var + lv;
      const double dlv = w * (1.0 - err * err * inv_var) * scale;  // dL/dlv
      const double s_lo = sigmoid(lv1 - lo), s_hi = sigmoid(hi - raw);
      dy(d, j) = float(w * 2.0 * err * inv_var * scale);
      dy(D + d, j) = float(dlv * s_lo * s_hi);
      bound_grads_[size_t(d)] += float(dlv * s_lo * (1.0 - s_hi));
      bound_grads_[size_t(D + d)] += float(dlv * (1.0 - s_lo));
    }
  net.backward(ws_, dy_.cmap(), nn::GradMode::overwrite, nullptr);
  return sum * w;
}

double GaussianEnsemble::objective(std::span<const nn::ConstMatMap> xs, std::span<const nn::ConstMatMap> ys, double* nll) {
  if (xs.size() != nets_.size() || ys.size() != nets_.size())
    throw std::invalid_argument("GaussianEnsemble: one batch per member");
  std::fill(bound_grads_.begin(), bound_grads_.end(), 0.0f);
  double total = 0.0, nll_sum = 0.0;
  for (int m = 0; m < members(); ++m) {
    const double l = member_nll(m, xs[size_t(m)], ys[size_t(m)], 1.0);
    nll_sum += l;
    total += l;
    // Weight decay on W only (official: the layers' weights, not their biases).
    nn::Mlp& net = nets_[size_t(m)];
    for (size_t l_i = 0; l_i < net.layers().size(); ++l_i) {
      const nn::Dense& layer = net.layers()[l_i];
      const float wd = options_.weight_decay[l_i];
      if (wd == 0.0f) continue;
      const nn::ConstMatMap W = layer.weight(static_cast<const float*>(net.params().data()));
      layer.weight(net.grads().data()) += wd * W;
      total += 0.5 * wd * W.cast<double>().squaredNorm();
    }
  }
  const int D = options_.out;
  for (int d = 0; d < D; ++d) {
    total += options_.bound_penalty * (double(bounds_[size_t(d)]) - bounds_[size_t(D + d)]);
    bound_grads_[size_t(d)] += options_.bound_penalty;
    bound_grads_[size_t(D + d)] -= options_.bound_penalty;
  }
  if (nll) *nll = nll_sum / members();
  return total;
}

double GaussianEnsemble::train_step(std::span<const nn::ConstMatMap> xs, std::span<const nn::ConstMatMap> ys, double* nll) {
  const double total = objective(xs, ys, nll);
  for (int m = 0; m < members(); ++m) adams_[size_t(m)].step(nets_[size_t(m)].params(), nets_[size_t(m)].grads());
  bound_adam_.step(bounds_, bound_grads_);
  return total;
}

double GaussianEnsemble::mse(int m, nn::ConstMatMap x, nn::ConstMatMap target) {
  const nn::ConstMatMap y = nets_[size_t(m)].forward(ws_, x);
  const int D = options_.out;
  double sum = 0.0;
  for (Eigen::Index j = 0; j < y.cols(); ++j)
    for (int d = 0; d < D; ++d) {
      const double e = double(y(d, j)) - target(d, j);
      sum += e * e;
    }
  return y.cols() > 0 ? sum / (double(y.cols()) * D) : 0.0;
}

void GaussianEnsemble::save(nn::ByteWriter& w) const {
  w.put<uint32_t>(uint32_t(nets_.size()));
  for (size_t m = 0; m < nets_.size(); ++m) {
    nn::save_params(w, nets_[m]);
    nn::save_adam(w, adams_[m]);
  }
  w.put_array(std::span<const float>(bounds_));
  nn::save_adam(w, bound_adam_);
}

void GaussianEnsemble::load(nn::ByteReader& r) {
  if (r.get<uint32_t>() != nets_.size()) throw std::runtime_error("mbpo state: another ensemble size");
  for (size_t m = 0; m < nets_.size(); ++m) {
    nn::load_params(r, nets_[m]);
    nn::load_adam(r, adams_[m]);
  }
  r.get_array(std::span<float>(bounds_));
  nn::load_adam(r, bound_adam_);
}

}  // namespace siglab::mbpo
