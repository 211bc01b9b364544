// An outside algorithm on siglab::nn and siglab::rl: DDPG with clipped double-Q targets (TD3
// without the delay and the target smoothing), and the MCAC bound as an option. Copy it to start
// an algorithm that needs networks; examples/plugin-template explains the plugin side step by step.
//
//   y = r + gamma * mask * min_i Qbar_i(s', mu_bar(s'))     (rl::critic_target; MCAC: max(y, G))
//   critics: MSE to y, one Adam step each;  actor: maximise Q_1(s, mu(s));  soft target updates
#include <siglab/nn/adam.hpp>
#include <siglab/nn/checkpoint.hpp>
#include <siglab/nn/mlp.hpp>
#include <siglab/nn/param_ops.hpp>
#include <siglab/nn/twin_critic.hpp>
#include <siglab/rl/targets.hpp>
#include <siglab/sdk/config.hpp>
#include <siglab/sdk/plugin.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

namespace nn = siglab::nn;
namespace sdk = siglab::sdk;

class Ddpg final : public sdk::Algorithm {
 public:
  static constexpr const char* name = "ddpg";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description = "out-of-tree DDPG with clipped double-Q on siglab::nn and siglab::rl";
  // A named delimiter: a ')' followed by '"' inside a description cannot end the string early.
  static constexpr const char* config_schema = R"schema({
    "type": "object", "additionalProperties": false,
    "properties": {
      "hidden": {"type": "array", "items": {"type": "integer", "minimum": 1}, "default": [64, 64]},
      "lr": {"type": "number", "default": 0.001, "minimum": 0, "description": "Adam rate (actor and critics)"},
      "gamma": {"type": "number", "default": 0.99, "minimum": 0, "maximum": 1},
      "tau": {"type": "number", "default": 0.005, "minimum": 0, "maximum": 1},
      "noise": {"type": "number", "default": 0.1, "minimum": 0, "description": "acting noise std"},
      "batch_size": {"type": "integer", "default": 64, "minimum": 1},
      "mcac": {"type": "boolean", "default": false, "description": "lower-bound targets by the Monte Carlo return"}
    }})schema";

  explicit Ddpg(const sdk::Context& ctx)
      : obs_(static_cast<int>(ctx.env_spec().obs_dim)), act_(static_cast<int>(ctx.env_spec().act_dim)),
        host_(ctx.host()), rng_(ctx.seed()) {
    // ConfigReader falls back on the schema's defaults: they are written once, above.
    const sdk::ConfigReader r(ctx.config(), name, config_schema);
    const std::vector<int> hidden = r.widths("hidden");
    lr_ = r.get<float>("lr");
    gamma_ = r.get<float>("gamma");
    tau_ = r.get<float>("tau");
    noise_ = r.get<double>("noise");
    batch_size_ = r.get<uint32_t>("batch_size");
    mcac_ = r.get<bool>("mcac");
    actor_ = nn::Mlp(nn::MlpSpec{obs_, hidden, act_, nn::Activation::relu, nn::Activation::tanh});
    actor_.init(nn::Init::pytorch_default, rng_);
    target_actor_ = actor_;
    critics_ = nn::TwinCritic(obs_, act_, hidden, nn::Init::pytorch_default, lr_, rng_);
    actor_opt_ = nn::Adam(actor_.params().size(), nn::AdamOptions{lr_});
  }

  sdk::AlgorithmInfo info() const override {
    sdk::AlgorithmInfo i;
    i.batch_size = batch_size_;
    i.wants_demos = mcac_;
    i.mc_returns = mcac_;
    return i;
  }

  void act(const float* obs, uint32_t n, bool deterministic, float* out) override {
    const nn::ConstMatMap a = actor_.forward(act_ws_, nn::batch_view(obs, obs_, static_cast<int>(n)));
    for (uint32_t j = 0; j < n; ++j)
      for (int i = 0; i < act_; ++i) {
        const double noisy = a(i, j) + (deterministic ? 0.0 : noise_ * rng_.normal());
        out[j * act_ + i] = static_cast<float>(std::clamp(noisy, -1.0, 1.0));
      }
  }

  void update(const siglab_batch& b, const siglab_batch*, int64_t) override {
    if (b.n == 0 || b.seq_len != 1 || static_cast<int>(b.obs_dim) != obs_ || static_cast<int>(b.act_dim) != act_ ||
        (mcac_ && !b.mc_return))
      throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "ddpg: batch of the wrong shape");
    const int n = static_cast<int>(b.n);
    const nn::ConstMatMap obs = nn::batch_view(b.obs, obs_, n), next_obs = nn::batch_view(b.next_obs, obs_, n);
    const nn::ConstMatMap next_value = critics_.target_min(next_obs, target_actor_.forward(target_ws_, next_obs));
    y_.resize(1, n);
    siglab::rl::critic_target({b.reward, b.n}, {b.mask, b.n}, {next_value.data(), b.n},
                              mcac_ ? std::span<const float>{b.mc_return, b.n} : std::span<const float>{},
                              siglab::rl::TargetOptions{gamma_, mcac_}, {y_.data(), b.n});
    const nn::TwinCritic::Loss critic = critics_.mse(obs, nn::batch_view(b.act, act_, n), y_.cmap());
    if (!std::isfinite(critic.loss)) throw sdk::Error(SIGLAB_E_NUMERIC, "ddpg: critic loss diverged");
    critics_.step(0.0f);

    double q_sum = 0.0;
    const nn::ConstMatMap a = actor_.forward(actor_ws_, obs);
    const nn::ConstMatMap d_action = critics_.action_grad(obs, a, -1.0f / n, nn::TwinCritic::Reduce::first, &q_sum);
    actor_.backward(actor_ws_, d_action, nn::GradMode::overwrite, nullptr);
    actor_opt_.step(actor_.params(), actor_.grads());
    nn::soft_update(target_actor_.params(), actor_.params(), tau_);
    critics_.soft_update(tau_);
    host_.report("ddpg/critic_loss", critic.loss);
    host_.report("ddpg/actor_loss", -q_sum / n);
  }

 private:
  int obs_, act_;
  sdk::Host host_;
  sdk::Rng rng_;
  float lr_ = 0, gamma_ = 0, tau_ = 0;
  double noise_ = 0;
  uint32_t batch_size_ = 0;
  bool mcac_ = false;
  nn::Mlp actor_, target_actor_;
  nn::TwinCritic critics_;
  nn::Adam actor_opt_;
  nn::MlpWorkspace act_ws_, actor_ws_, target_ws_;
  nn::Tensor y_;
};

}  // namespace

SIGLAB_PLUGIN("ddpg-plugin", "1.0.0", Ddpg)
