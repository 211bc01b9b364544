#include "td3.hpp"

#include "actor_critic.hpp"

#include <siglab/nn/checkpoint.hpp>
#include <siglab/nn/param_ops.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace siglab::algorithms {

using nn::ConstMatMap;
using nn::MatMap;

namespace {
constexpr auto kTd3Schema = join_literals(R"json({
  "type": "object",
  "additionalProperties": false,
  "properties": {)json", kActorCriticSchemaKeys, R"json(,
    "policy_noise": {"type": "number", "default": 0.2, "minimum": 0, "description": "std of the target policy smoothing noise"},
    "noise_clip": {"type": "number", "default": 0.5, "minimum": 0, "description": "clip of the target policy smoothing noise"},
    "exploration_noise": {"type": "number", "default": 0.1, "minimum": 0, "description": "std of the Gaussian acting noise (actions clipped to [-1,1])"},
    "policy_delay": {"type": "integer", "default": 2, "minimum": 1, "maximum": 1000, "description": "critic updates per actor and target update"},
    "init": {"type": "string", "enum": ["pytorch", "xavier"], "default": "pytorch", "description": "initialiser of all networks"}
  }
})json");
}  // namespace

const char* const Td3::config_schema = kTd3Schema.data();

namespace {

float clampf(double x, double lo, double hi) { return static_cast<float>(std::min(std::max(x, lo), hi)); }

}  // namespace

Td3Config Td3Config::from_json(const nlohmann::json& j) { return read(sdk::ConfigReader(j, "td3", Td3::config_schema)); }

Td3Config Td3Config::read(const sdk::ConfigReader& r) {
  Td3Config c;
  read_actor_critic_keys(r, c);
  r.read("policy_noise", c.policy_noise);
  r.read("noise_clip", c.noise_clip);
  r.read("exploration_noise", c.exploration_noise);
  r.read("policy_delay", c.policy_delay);
  c.init = r.choice<nn::Init>("init", {{"pytorch", nn::Init::pytorch_default}, {"xavier", nn::Init::xavier_uniform}});
  return c;  // every range is the schema's, which the reader checks
}

Td3::Td3(const sdk::Context& ctx)
    : Td3(Td3Config::from_json(ctx.config()), static_cast<int>(ctx.env_spec().obs_dim),
          static_cast<int>(ctx.env_spec().act_dim), ctx.seed(), ctx.host()) {}

Td3::Td3(const Td3Config& config, int obs_dim, int act_dim, uint64_t seed, const siglab_host* host)
    : ActorCriticBase(config, obs_dim, act_dim, seed, host, name) {
  actor_ = nn::Mlp(nn::MlpSpec{obs_dim, config.hidden, act_dim, nn::Activation::relu, nn::Activation::tanh});
  actor_.init(config.init, rng_);
  target_actor_ = actor_;
  critics_ = nn::TwinCritic(obs_dim, act_dim, config.hidden, config.init, config.critic_lr, rng_);
  actor_opt_ = nn::Adam(actor_.params().size(), nn::AdamOptions{config.actor_lr});
}

void Td3::act(const float* obs, uint32_t n, bool deterministic, float* act) {
  const int cols = static_cast<int>(n);
  const ConstMatMap a = actor_.forward(act_ws_, nn::batch_view(obs, obs_dim_, cols));
  MatMap out = nn::map_of(act, act_dim_, cols, act_dim_);
  out = a;
  if (!deterministic)
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < act_dim_; ++i)
        out(i, j) = clampf(out(i, j) + config_.exploration_noise * rng_.normal(), -1.0, 1.0);
}

void Td3::compute_target(const siglab_batch& b) {
  const int n = static_cast<int>(b.n);
  const ConstMatMap next_obs = nn::batch_view(b.next_obs, obs_dim_, n);
  const ConstMatMap a_bar = target_actor_.forward(target_actor_ws_, next_obs);
  // Target policy smoothing: clipped noise, then the action clipped to [-1, 1].
  next_action_.resize(act_dim_, n);
  MatMap a = next_action_.map();
  const double c = config_.noise_clip;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < act_dim_; ++i) {
      const double noise = std::clamp(config_.policy_noise * rng_.normal(), -c, c);
      a(i, j) = clampf(a_bar(i, j) + noise, -1.0, 1.0);
    }
  const ConstMatMap next_value = critics_.target_min(next_obs, next_action_.cmap());
  td_target(b, next_value.data());
}

Td3::CriticLoss Td3::critic_loss(const siglab_batch& b) {
  const int n = static_cast<int>(b.n);
  const nn::TwinCritic::Loss l =
      critics_.mse(nn::batch_view(b.obs, obs_dim_, n), nn::batch_view(b.act, act_dim_, n), y_.cmap());
  return {l.loss, l.q_mean};
}

double Td3::actor_loss(const siglab_batch& b) {
  const int n = static_cast<int>(b.n);
  const ConstMatMap obs = nn::batch_view(b.obs, obs_dim_, n);
  const ConstMatMap a = actor_.forward(actor_ws_, obs);
  double q1_sum = 0.0;
  const ConstMatMap d_action =
      critics_.action_grad(obs, a, -1.0f / static_cast<float>(n), nn::TwinCritic::Reduce::first, &q1_sum);
  actor_.backward(actor_ws_, d_action, nn::GradMode::overwrite, nullptr);
  return -q1_sum / n;
}

double Td3::actor_penalty(const siglab_batch* /*demos*/) { return 0.0; }

void Td3::update(const siglab_batch& b, const siglab_batch* demos, int64_t /*timestep*/) {
  check_batch(b);
  compute_target(b);
  const CriticLoss c = critic_loss(b);
  require_finite_loss(c.loss, "critic");
  critics_.step(config_.critic_grad_clip);
  ++updates_;

  if (updates_ % config_.policy_delay == 0) {
    // Two statements: actor_loss writes the actor's gradients and actor_penalty adds to them, and
    // C++ leaves the evaluation order of the operands of + unspecified.
    double la = actor_loss(b);
    la += actor_penalty(demos);
    require_finite_loss(la, "actor");
    step_actor();
    nn::soft_update(target_actor_.params(), actor_.params(), config_.tau);
    critics_.soft_update(config_.tau);
    last_actor_loss_ = la;
    host_.report("loss/actor", la);
  }
  host_.report("loss/critic", c.loss);
  host_.report("q/mean", c.q_mean);
}

namespace {
constexpr uint32_t kMagic = 0x31334454;  // "TD31"
}

std::vector<uint8_t> Td3::save_state() const {
  return save_framed_state(kMagic, obs_dim_, act_dim_, [&](nn::ByteWriter& w) {
    nn::save_params(w, actor_);
    nn::save_params(w, target_actor_);
    critics_.save_networks(w);
    nn::save_adam(w, actor_opt_);
    critics_.save_optimisers(w);
    w.put(updates_);
    w.put(last_actor_loss_);
    nn::save_rng(w, rng_);
  });
}

void Td3::load_state(std::span<const uint8_t> bytes) {
  load_framed_state(*this, bytes, kMagic, "TD3", obs_dim_, act_dim_, name_of(), [&](nn::ByteReader& r) {
    Td3 next = *this;
    nn::load_params(r, next.actor_);
    nn::load_params(r, next.target_actor_);
    next.critics_.load_networks(r);
    nn::load_adam(r, next.actor_opt_);
    next.critics_.load_optimisers(r);
    next.updates_ = r.get<int64_t>();
    next.last_actor_loss_ = r.get<double>();
    nn::load_rng(r, next.rng_);
    return next;
  });
}

}  // namespace siglab::algorithms
