#include "sac.hpp"

#include "actor_critic.hpp"

#include <siglab/nn/checkpoint.hpp>
#include <siglab/nn/param_ops.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace siglab::algorithms {

using nn::ConstMatMap;
using nn::MatMap;

namespace {
constexpr auto kSacSchema = join_literals(R"json({
  "type": "object",
  "additionalProperties": false,
  "properties": {)json", kActorCriticSchemaKeys, R"json(,
    "alpha_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of log alpha (auto_alpha)"},
    "alpha": {"type": "number", "default": 0.2, "minimum": 0, "description": "entropy temperature; the initial value with auto_alpha"},
    "auto_alpha": {"type": "boolean", "default": false, "description": "tune alpha towards target_entropy"},
    "target_entropy": {"type": "number", "description": "entropy target of auto_alpha; default -act_dim"},
    "target_update_interval": {"type": "integer", "default": 1, "minimum": 1, "maximum": 100000, "description": "updates between soft target updates"},
    "actor_init": {"type": "string", "enum": ["xavier", "pytorch"], "default": "xavier", "description": "actor initialiser"},
    "critic_init": {"type": "string", "enum": ["xavier", "pytorch"], "default": "pytorch", "description": "critic initialiser"}
  }
})json");
}  // namespace

const char* const Sac::config_schema = kSacSchema.data();

SacConfig SacConfig::from_json(const nlohmann::json& j) { return read(sdk::ConfigReader(j, "sac", Sac::config_schema)); }

SacConfig SacConfig::read(const sdk::ConfigReader& r) {
  SacConfig c;
  read_actor_critic_keys(r, c);
  r.read("alpha_lr", c.alpha_lr);
  r.read("alpha", c.alpha);
  r.read("auto_alpha", c.auto_alpha);
  c.target_entropy = r.get_optional<float>("target_entropy");
  r.read("target_update_interval", c.target_update_interval);
  const std::initializer_list<std::pair<const char*, nn::Init>> inits = {{"xavier", nn::Init::xavier_uniform},
                                                                         {"pytorch", nn::Init::pytorch_default}};
  c.actor_init = r.choice("actor_init", inits);
  c.critic_init = r.choice("critic_init", inits);
  // Ranges are the schema's (the reader checks them); what spans two keys is checked here.
  r.require(!c.auto_alpha || c.alpha > 0, "auto_alpha needs alpha > 0 (its initial value)");
  return c;
}

Sac::Sac(const sdk::Context& ctx)
    : Sac(SacConfig::from_json(ctx.config()), static_cast<int>(ctx.env_spec().obs_dim),
          static_cast<int>(ctx.env_spec().act_dim), ctx.seed(), ctx.host()) {}

Sac::Sac(const SacConfig& config, int obs_dim, int act_dim, uint64_t seed, const siglab_host* host)
    : ActorCriticBase(config, obs_dim, act_dim, seed, host, name) {
  target_entropy_ = config.target_entropy.value_or(-static_cast<float>(act_dim));
  actor_ = nn::Mlp(nn::MlpSpec{obs_dim, config.hidden, 2 * act_dim, nn::Activation::relu, nn::Activation::identity});
  actor_.init(config.actor_init, rng_);
  critics_ = nn::TwinCritic(obs_dim, act_dim, config.hidden, config.critic_init, config.critic_lr, rng_);
  actor_opt_ = nn::Adam(actor_.params().size(), nn::AdamOptions{config.actor_lr});
  log_alpha_.assign(1, std::log(config.alpha > 0 ? config.alpha : 1.0f));
  log_alpha_grad_.assign(1, 0.0f);
  alpha_opt_ = nn::Adam(1, nn::AdamOptions{config.alpha_lr});
  alpha_ = config.alpha;
}

void Sac::act(const float* obs, uint32_t n, bool deterministic, float* act) {
  const int cols = static_cast<int>(n);
  const ConstMatMap head = actor_.forward(act_ws_, nn::batch_view(obs, obs_dim_, cols));
  MatMap out = nn::map_of(act, act_dim_, cols, act_dim_);
  if (deterministic) {
    nn::TanhGaussian::deterministic(head, out);
  } else {
    act_head_.sample(head, rng_);
    out = act_head_.action();
  }
}

ConstMatMap Sac::first_steps(const float* rows, int dim, const siglab_batch& b) {
  return nn::map_of(rows, dim, static_cast<int>(b.n), dim * static_cast<int>(b.seq_len));
}

void Sac::sample_policy(nn::MlpWorkspace& ws, ConstMatMap obs, nn::TanhGaussian& head) {
  head.sample(actor_.forward(ws, obs), rng_);
}

void Sac::soft_values(ConstMatMap next_obs) {
  // a' ~ pi(s') with the current actor, then the soft value of the target critics. In chunks of
  // columns: GQE asks for thousands, whose 256-wide activations would no longer fit in L2 (the
  // products then wait on memory); the noise is drawn column by column either way, so chunking
  // changes no draw.
  constexpr int kChunk = 256;
  const int cols = static_cast<int>(next_obs.cols());
  next_value_.resize(1, cols);
  for (int first = 0; first < cols; first += kChunk) {
    const int n = std::min(kChunk, cols - first);
    const ConstMatMap obs = nn::map_of(next_obs.data() + std::size_t(first) * next_obs.outerStride(),
                                       static_cast<int>(next_obs.rows()), n, static_cast<int>(next_obs.outerStride()));
    sample_policy(actor_ws_, obs, head_);
    next_value_.map().middleCols(first, n) = critics_.target_min(obs, head_.action()) - alpha_ * head_.log_prob();
  }
}

void Sac::compute_target(const siglab_batch& b) {
  const int n = static_cast<int>(b.n);
  soft_values(nn::batch_view(b.next_obs, obs_dim_, n));
  td_target(b, next_value_.data());
}

double Sac::critic_penalty(const siglab_batch& /*batch*/) { return 0.0; }

Sac::CriticLoss Sac::critic_loss(const siglab_batch& b) {
  const nn::TwinCritic::Loss l = critics_.mse(first_steps(b.obs, obs_dim_, b), first_steps(b.act, act_dim_, b), y_.cmap());
  return {l.loss, l.q_mean};
}

Sac::ActorLoss Sac::actor_loss(const siglab_batch& b, const ConstMatMap* eps) {
  const int n = static_cast<int>(b.n);
  const ConstMatMap obs = first_steps(b.obs, obs_dim_, b);
  const ConstMatMap head = actor_.forward(actor_ws_, obs);
  if (eps) head_.sample_with(head, *eps);
  else head_.sample(head, rng_);
  const float inv_n = 1.0f / static_cast<float>(n);
  double q_min_sum = 0.0;
  // dL/da of -mean min_i Q_i(s, a~).
  const ConstMatMap d_action =
      critics_.action_grad(obs, head_.action(), -inv_n, nn::TwinCritic::Reduce::min, &q_min_sum);
  const ConstMatMap logp = head_.log_prob();
  const double loss = (static_cast<double>(alpha_) * logp.cast<double>().sum() - q_min_sum) / n;
  d_logp_.resize(1, n);
  d_logp_.map().setConstant(alpha_ * inv_n);
  d_head_.resize(2 * act_dim_, n);
  head_.backward(d_action, d_logp_.cmap(), d_head_.map());
  actor_.backward(actor_ws_, d_head_.cmap(), nn::GradMode::overwrite, nullptr);
  return {loss, static_cast<double>(logp.cast<double>().sum()) / n};
}

void Sac::update(const siglab_batch& b, const siglab_batch* /*demos*/, int64_t /*timestep*/) {
  check_batch(b);
  compute_target(b);

  const CriticLoss c = critic_loss(b);
  const double penalty = critic_penalty(b);
  require_finite_loss(c.loss, "critic");
  require_finite_loss(penalty, "critic");
  critics_.step(config_.critic_grad_clip);

  const ActorLoss a = actor_loss(b);
  require_finite_loss(a.loss, "actor");
  step_actor();

  double alpha_loss = 0.0;
  if (config_.auto_alpha) {
    // L = -log_alpha * mean(log pi + target_entropy), log pi detached.
    const double mean_term = a.log_pi_mean + target_entropy_;
    alpha_loss = -static_cast<double>(log_alpha_[0]) * mean_term;
    log_alpha_grad_[0] = static_cast<float>(-mean_term);
    alpha_opt_.step(log_alpha_, log_alpha_grad_);
    alpha_ = std::exp(log_alpha_[0]);
  }

  ++updates_;
  if (updates_ % config_.target_update_interval == 0) critics_.soft_update(config_.tau);

  host_.report("loss/critic", c.loss);
  host_.report("loss/actor", a.loss);
  host_.report("q/mean", c.q_mean);
  host_.report("alpha", alpha_);
  host_.report("entropy", -a.log_pi_mean);
  if (config_.auto_alpha) host_.report("loss/alpha", alpha_loss);
}

namespace {
constexpr uint32_t kMagic = 0x31434153;  // "SAC1"
}

std::vector<uint8_t> Sac::save_state() const {
  return save_framed_state(kMagic, obs_dim_, act_dim_, [&](nn::ByteWriter& w) {
    nn::save_params(w, actor_);
    critics_.save_networks(w);
    nn::save_adam(w, actor_opt_);
    critics_.save_optimisers(w);
    w.put_array(std::span<const float>(log_alpha_));
    nn::save_adam(w, alpha_opt_);
    w.put(alpha_);
    w.put(updates_);
    nn::save_rng(w, rng_);
  });
}

void Sac::load_state(std::span<const uint8_t> bytes) {
  load_framed_state(*this, bytes, kMagic, "SAC", obs_dim_, act_dim_, name_of(), [&](nn::ByteReader& r) {
    Sac next = *this;
    nn::load_params(r, next.actor_);
    next.critics_.load_networks(r);
    nn::load_adam(r, next.actor_opt_);
    next.critics_.load_optimisers(r);
    r.get_array(std::span<float>(next.log_alpha_));
    nn::load_adam(r, next.alpha_opt_);
    next.alpha_ = r.get<float>();
    next.updates_ = r.get<int64_t>();
    nn::load_rng(r, next.rng_);
    return next;
  });
}

}  // namespace siglab::algorithms
