#include "sac.hpp"

#include <siglab/nn/checkpoint.hpp>
#include <siglab/nn/param_ops.hpp>
#include <siglab/rl/targets.hpp>

#include <cmath>
#include <cstring>
#include <string>

namespace siglab::algorithms {

using nn::ConstMatMap;
using nn::MatMap;
using sdk::Error;

const char* const Sac::config_schema = R"json({
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "hidden": {"type": "array", "items": {"type": "integer", "minimum": 1, "maximum": 4096}, "maxItems": 16, "default": [256, 256], "description": "hidden layer widths of actor and critics (ReLU)"},
    "actor_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of the actor"},
    "critic_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of both critics"},
    "alpha_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of log alpha (auto_alpha)"},
    "gamma": {"type": "number", "default": 0.99, "minimum": 0, "maximum": 1, "description": "discount"},
    "tau": {"type": "number", "default": 0.005, "minimum": 0, "maximum": 1, "description": "soft target update rate"},
    "alpha": {"type": "number", "default": 0.2, "minimum": 0, "description": "entropy temperature; the initial value with auto_alpha"},
    "auto_alpha": {"type": "boolean", "default": false, "description": "tune alpha towards target_entropy"},
    "target_entropy": {"type": "number", "description": "entropy target of auto_alpha; default -act_dim"},
    "batch_size": {"type": "integer", "default": 256, "minimum": 1, "maximum": 65536, "description": "transitions per update"},
    "target_update_interval": {"type": "integer", "default": 1, "minimum": 1, "maximum": 100000, "description": "updates between soft target updates"},
    "critic_grad_clip": {"type": "number", "default": 0, "minimum": 0, "description": "max joint gradient norm of the critics; 0 disables"},
    "actor_grad_clip": {"type": "number", "default": 0, "minimum": 0, "description": "max gradient norm of the actor; 0 disables"},
    "mcac": {"type": "boolean", "default": false, "description": "Monte Carlo augmented targets y = max(y, G_t); also asks for demos"},
    "use_demos": {"type": "boolean", "default": false, "description": "seed the replay buffer with demonstrations (implied by mcac)"},
    "pretrain_updates": {"type": "integer", "default": 0, "minimum": 0, "maximum": 100000000, "description": "updates on demonstrations alone before the online loop"},
    "actor_init": {"type": "string", "enum": ["xavier", "pytorch"], "default": "xavier", "description": "actor initialiser"},
    "critic_init": {"type": "string", "enum": ["xavier", "pytorch"], "default": "pytorch", "description": "critic initialiser"}
  }
})json";

namespace {
std::span<const float> column(const float* p, uint32_t n) { return {p, n}; }
}  // namespace

SacConfig SacConfig::from_json(const nlohmann::json& j) { return read(sdk::ConfigReader(j, "sac", Sac::config_schema), SacConfig{}); }

SacConfig SacConfig::read(const sdk::ConfigReader& r, SacConfig c) {
  c.hidden = r.widths("hidden", c.hidden);
  c.actor_lr = r.get("actor_lr", c.actor_lr);
  c.critic_lr = r.get("critic_lr", c.critic_lr);
  c.alpha_lr = r.get("alpha_lr", c.alpha_lr);
  c.gamma = r.get("gamma", c.gamma);
  c.tau = r.get("tau", c.tau);
  c.alpha = r.get("alpha", c.alpha);
  c.auto_alpha = r.get("auto_alpha", c.auto_alpha);
  if (r.has("target_entropy")) c.target_entropy = r.get("target_entropy", 0.0f);
  c.batch_size = r.get("batch_size", c.batch_size);
  c.target_update_interval = r.get("target_update_interval", c.target_update_interval);
  c.critic_grad_clip = r.get("critic_grad_clip", c.critic_grad_clip);
  c.actor_grad_clip = r.get("actor_grad_clip", c.actor_grad_clip);
  c.mcac = r.get("mcac", c.mcac);
  c.use_demos = r.get("use_demos", c.use_demos);
  c.pretrain_updates = r.get("pretrain_updates", c.pretrain_updates);
  const std::initializer_list<std::pair<const char*, nn::Init>> inits = {{"xavier", nn::Init::xavier_uniform},
                                                                         {"pytorch", nn::Init::pytorch_default}};
  c.actor_init = r.choice("actor_init", c.actor_init, inits);
  c.critic_init = r.choice("critic_init", c.critic_init, inits);
  r.require(c.gamma >= 0 && c.gamma <= 1, "gamma must be in [0, 1]");
  r.require(c.tau >= 0 && c.tau <= 1, "tau must be in [0, 1]");
  r.require(c.actor_lr >= 0 && c.critic_lr >= 0 && c.alpha_lr >= 0, "learning rates must be >= 0");
  r.require(c.alpha >= 0, "alpha must be >= 0");
  r.require(!c.auto_alpha || c.alpha > 0, "auto_alpha needs alpha > 0 (its initial value)");
  r.require(c.batch_size >= 1, "batch_size must be >= 1");
  r.require(c.target_update_interval >= 1, "target_update_interval must be >= 1");
  r.require(c.critic_grad_clip >= 0 && c.actor_grad_clip >= 0, "gradient clips must be >= 0");
  return c;
}

Sac::Sac(const sdk::Context& ctx)
    : Sac(SacConfig::from_json(ctx.config()), static_cast<int>(ctx.env_spec().obs_dim),
          static_cast<int>(ctx.env_spec().act_dim), ctx.seed(), ctx.host()) {}

Sac::Sac(const SacConfig& config, int obs_dim, int act_dim, uint64_t seed, const siglab_host* host)
    : config_(config), obs_dim_(obs_dim), act_dim_(act_dim), host_(host), rng_(seed) {
  if (obs_dim <= 0 || act_dim <= 0) throw Error(SIGLAB_E_INVALID_ARGUMENT, "sac: obs_dim and act_dim must be > 0");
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

sdk::AlgorithmInfo Sac::info() const {
  sdk::AlgorithmInfo i;
  i.batch_size = config_.batch_size;
  i.seq_len = 1;
  i.wants_demos = config_.mcac || config_.use_demos;
  i.pretrain_updates = config_.pretrain_updates;
  i.mc_returns = config_.mcac;
  return i;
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

void Sac::check_batch(const siglab_batch& b) const {
  if (b.n == 0 || b.seq_len != info().seq_len || static_cast<int>(b.obs_dim) != obs_dim_ ||
      static_cast<int>(b.act_dim) != act_dim_ || !b.obs || !b.act || !b.reward || !b.next_obs || !b.mask ||
      (b.seq_len > 1 && !b.valid))
    throw Error(SIGLAB_E_INVALID_ARGUMENT, std::string(name_of()) + " update: batch with missing arrays or the wrong dims");
  if (config_.mcac && !b.mc_return)
    throw Error(SIGLAB_E_INVALID_ARGUMENT, std::string(name_of()) + " update: mcac needs mc_return in the batch");
}

ConstMatMap Sac::first_steps(const float* rows, int dim, const siglab_batch& b) {
  return nn::map_of(rows, dim, static_cast<int>(b.n), dim * static_cast<int>(b.seq_len));
}

void Sac::sample_policy(nn::MlpWorkspace& ws, ConstMatMap obs, nn::TanhGaussian& head) {
  head.sample(actor_.forward(ws, obs), rng_);
}

void Sac::soft_values(ConstMatMap next_obs) {
  // a' ~ pi(s') with the current actor, then the soft value of the target critics.
  sample_policy(actor_ws_, next_obs, head_);
  next_value_.resize(1, static_cast<int>(next_obs.cols()));
  next_value_.map() = critics_.target_min(next_obs, head_.action()) - alpha_ * head_.log_prob();
}

void Sac::compute_target(const siglab_batch& b) {
  const int n = static_cast<int>(b.n);
  soft_values(nn::batch_view(b.next_obs, obs_dim_, n));
  y_.resize(1, n);
  rl::critic_target(column(b.reward, b.n), column(b.mask, b.n), {next_value_.data(), b.n},
                    config_.mcac ? column(b.mc_return, b.n) : std::span<const float>{},
                    rl::TargetOptions{config_.gamma, config_.mcac}, {y_.data(), b.n});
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
  if (!std::isfinite(c.loss) || !std::isfinite(penalty))
    throw Error(SIGLAB_E_NUMERIC, std::string(name_of()) + ": critic loss diverged (NaN/Inf)");
  critics_.step(config_.critic_grad_clip);

  const ActorLoss a = actor_loss(b);
  if (!std::isfinite(a.loss)) throw Error(SIGLAB_E_NUMERIC, std::string(name_of()) + ": actor loss diverged (NaN/Inf)");
  if (config_.actor_grad_clip > 0) nn::clip_grad_norm({actor_.grads()}, config_.actor_grad_clip);
  actor_opt_.step(actor_.params(), actor_.grads());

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
  nn::ByteWriter w;
  w.put(kMagic);
  w.put<int32_t>(obs_dim_);
  w.put<int32_t>(act_dim_);
  nn::save_params(w, actor_);
  critics_.save_networks(w);
  nn::save_adam(w, actor_opt_);
  critics_.save_optimisers(w);
  w.put_array(std::span<const float>(log_alpha_));
  nn::save_adam(w, alpha_opt_);
  w.put(alpha_);
  w.put(updates_);
  nn::save_rng(w, rng_);
  return w.take();
}

void Sac::load_state(std::span<const uint8_t> bytes) {
  try {
    nn::ByteReader r(bytes);
    if (r.get<uint32_t>() != kMagic) throw std::runtime_error("not a SAC state");
    if (r.get<int32_t>() != obs_dim_ || r.get<int32_t>() != act_dim_)
      throw std::runtime_error("state of a task with other dimensions");
    // Read into a copy so a failed load leaves this instance as it was.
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
    if (!r.done()) throw std::runtime_error("trailing bytes");
    *this = std::move(next);
  } catch (const std::runtime_error& e) {
    throw Error(SIGLAB_E_INVALID_ARGUMENT, std::string(name_of()) + " load_state: " + e.what());
  }
}

}  // namespace siglab::algorithms
