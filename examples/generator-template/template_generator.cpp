// A siglab sample generator, start to finish: docs/plugins.md, section 6, walks through it.
//
// It fits a linear model of the task, s' - s = W [s; a; 1] and r = v [s; a; 1], by one SGD step
// per timestep on a batch of real transitions, and judges itself by the model's mean squared
// error (an exponential moving average of it, with its spread). Once that average is below
// `ready_loss` it imagines: `rollouts` trajectories of `horizon` steps from real start states,
// acting with the algorithm's policy, rewards snapped to the task's reward levels; it advises the
// host to take `sample_ratio` of each batch from them and says it is ready to switch. It never
// predicts a terminal (mask stays 1). A linear model suits Pendulum-like smooth tasks at best; it
// is here to show the calls, not to win.
#include <siglab/sdk/config.hpp>
#include <siglab/sdk/plugin.hpp>
#include <siglab/sdk/random.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

namespace sdk = siglab::sdk;

class TemplateGenerator final : public sdk::Generator {
 public:
  static constexpr const char* name = "template-generator";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description = "out-of-tree template: a linear model of s' - s and r, trained by SGD";
  static constexpr const char* config_schema = R"schema({
    "type": "object", "additionalProperties": false,
    "properties": {
      "batch_size": {"type": "integer", "default": 64, "minimum": 1, "description": "real transitions per model step"},
      "lr": {"type": "number", "default": 0.01, "minimum": 0, "description": "SGD step size"},
      "ready_loss": {"type": "number", "default": 0.05, "minimum": 0, "description": "model MSE (moving average) below which it imagines (and advises a switch)"},
      "horizon": {"type": "integer", "default": 5, "minimum": 1, "maximum": 1000, "description": "steps per imagined trajectory"},
      "rollouts": {"type": "integer", "default": 4, "minimum": 0, "maximum": 4096, "description": "trajectories per imagine call"},
      "sample_ratio": {"type": "number", "default": 0.25, "minimum": 0, "maximum": 1, "description": "share of each batch advised from imagined data once ready"}
    }})schema";

  explicit TemplateGenerator(const sdk::Context& ctx)
      : spec_(ctx.env_spec()), obs_(spec_.obs_dim), act_(spec_.act_dim), in_(obs_ + act_ + 1),
        weights_((obs_ + 1) * in_, 0.0f), host_(ctx.host()) {
    const sdk::ConfigReader r(ctx.config(), name, config_schema);
    r.read("batch_size", batch_size_);
    r.read("lr", lr_);
    r.read("ready_loss", ready_loss_);
    r.read("horizon", horizon_);
    r.read("rollouts", rollouts_);
    r.read("sample_ratio", sample_ratio_);
  }

  // Called once per timestep, before advise and imagine, once the host has real data.
  void train(const sdk::Sampler& real, int64_t) override {
    const siglab_batch b = real.sample(batch_size_);
    std::vector<float> x(in_), grad(weights_.size(), 0.0f), y(obs_ + 1);
    double squared = 0.0;
    for (uint32_t i = 0; i < b.n; ++i) {
      features(b.obs + i * obs_, b.act + i * act_, x.data());
      predict(x.data(), y.data());
      for (uint32_t k = 0; k <= obs_; ++k) {
        const float target = k < obs_ ? b.next_obs[i * obs_ + k] - b.obs[i * obs_ + k] : b.reward[i];
        const float err = y[k] - target;
        squared += double(err) * err;
        for (uint32_t j = 0; j < in_; ++j) grad[k * in_ + j] += 2.0f * err * x[j] / float(b.n);
      }
    }
    for (size_t j = 0; j < weights_.size(); ++j) weights_[j] -= lr_ * grad[j];
    const double loss = squared / (double(b.n) * (obs_ + 1));
    // Moving mean and variance of the loss (their first value is the loss itself).
    if (std::isnan(mean_)) mean_ = loss;
    const double d = loss - mean_;
    mean_ += 0.01 * d;
    var_ = 0.99 * (var_ + 0.01 * d * d);
    last_loss_ = loss;
    host_.report("template_generator/model_loss", loss);
  }

  // Called right after train; the host keeps the advice until the next call.
  sdk::Advice advise(int64_t) override {
    sdk::Advice a;
    const bool ready = mean_ < ready_loss_;  // false while mean_ is NaN
    a.horizon = ready ? horizon_ : 0;
    a.sample_ratio = ready ? sample_ratio_ : 0.0f;
    a.switch_ready = ready;
    a.model_loss = last_loss_;
    a.loss_mean = mean_;
    a.loss_std = std::sqrt(var_);
    return a;
  }

  // Called right after advise. Appends whole trajectories; appending nothing is fine.
  void imagine(const sdk::Sampler& starts, const sdk::Policy& policy, const sdk::TransitionSink& sink,
               int64_t) override {
    if (!(mean_ < ready_loss_) || rollouts_ == 0) return;
    const siglab_batch start = starts.sample(rollouts_);
    const uint32_t n = start.n;
    std::vector<float> s(start.obs, start.obs + size_t(n) * obs_), a(size_t(n) * act_), x(in_), y(obs_ + 1);
    std::vector<std::vector<float>> obs(n), act(n), reward(n), next(n);
    for (uint32_t h = 0; h < horizon_; ++h) {
      policy.act(s.data(), n, obs_, false, a.data(), act_);
      for (uint32_t i = 0; i < n; ++i) {
        float* si = s.data() + size_t(i) * obs_;
        features(si, a.data() + size_t(i) * act_, x.data());
        predict(x.data(), y.data());
        obs[i].insert(obs[i].end(), si, si + obs_);
        act[i].insert(act[i].end(), a.begin() + i * act_, a.begin() + (i + 1) * act_);
        reward[i].push_back(snap(y[obs_]));
        for (uint32_t k = 0; k < obs_; ++k) si[k] += y[k];
        next[i].insert(next[i].end(), si, si + obs_);
      }
    }
    for (uint32_t i = 0; i < n; ++i) {
      siglab_batch t{};  // mask, mc_return, is_demo, is_imagined and valid may stay NULL
      t.struct_size = sizeof t;
      t.n = horizon_;
      t.seq_len = 1;
      t.obs_dim = obs_;
      t.act_dim = act_;
      t.obs = obs[i].data();
      t.act = act[i].data();
      t.reward = reward[i].data();
      t.next_obs = next[i].data();
      sink.append(t);
    }
  }

 private:
  void features(const float* s, const float* a, float* x) const {
    std::copy(s, s + obs_, x);
    std::copy(a, a + act_, x + obs_);
    x[obs_ + act_] = 1.0f;
  }
  void predict(const float* x, float* y) const {
    for (uint32_t k = 0; k <= obs_; ++k) {
      float v = 0.0f;
      for (uint32_t j = 0; j < in_; ++j) v += weights_[k * in_ + j] * x[j];
      y[k] = v;
    }
  }
  // The nearest declared reward level; a continuous-reward task keeps the prediction.
  float snap(float r) const {
    if (spec_.reward_levels.empty()) return r;
    float best = spec_.reward_levels.front();
    for (float level : spec_.reward_levels)
      if (std::abs(level - r) < std::abs(best - r)) best = level;
    return best;
  }

  sdk::EnvSpec spec_;
  uint32_t obs_, act_, in_;
  std::vector<float> weights_;  // (obs + 1) rows: obs_dim deltas, then the reward
  sdk::Host host_;
  uint32_t batch_size_ = 0, horizon_ = 0, rollouts_ = 0;
  float lr_ = 0.0f, sample_ratio_ = 0.0f;
  double ready_loss_ = 0.0;
  double mean_ = std::nan(""), var_ = 0.0, last_loss_ = std::nan("");
};

}  // namespace

SIGLAB_PLUGIN("template-generator-plugin", "1.0.0", TemplateGenerator)
