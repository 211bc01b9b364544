#include "sac.hpp"

#include "nn/checkpoint.hpp"
#include "nn/param_ops.hpp"
#include "rl/targets.hpp"

#include <cmath>
#include <cstring>
#include <set>
#include <string>

namespace siglab::algorithms {

using nn::ConstMatMap;
using nn::MatMap;
using sdk::Error;

const char* const Sac::config_schema = R"json({
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "hidden": {"type": "array", "default": [256, 256], "description": "hidden layer widths of actor and critics (ReLU)"},
    "actor_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of the actor"},
    "critic_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of both critics"},
    "alpha_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of log alpha (auto_alpha)"},
    "gamma": {"type": "number", "default": 0.99, "minimum": 0, "maximum": 1, "description": "discount"},
    "tau": {"type": "number", "default": 0.005, "minimum": 0, "maximum": 1, "description": "soft target update rate"},
    "alpha": {"type": "number", "default": 0.2, "minimum": 0, "description": "entropy temperature; the initial value with auto_alpha"},
    "auto_alpha": {"type": "boolean", "default": false, "description": "tune alpha towards target_entropy"},
    "target_entropy": {"type": "number", "description": "entropy target of auto_alpha; default -act_dim"},
    "batch_size": {"type": "integer", "default": 256, "minimum": 1, "description": "transitions per update"},
    "target_update_interval": {"type": "integer", "default": 1, "minimum": 1, "description": "updates between soft target updates"},
    "critic_grad_clip": {"type": "number", "default": 0, "minimum": 0, "description": "max joint gradient norm of the critics; 0 disables"},
    "actor_grad_clip": {"type": "number", "default": 0, "minimum": 0, "description": "max gradient norm of the actor; 0 disables"},
    "mcac": {"type": "boolean", "default": false, "description": "Monte Carlo augmented targets y = max(y, G_t); also asks for demos"},
    "use_demos": {"type": "boolean", "default": false, "description": "seed the replay buffer with demonstrations (implied by mcac)"},
    "pretrain_updates": {"type": "integer", "default": 0, "minimum": 0, "description": "updates on demonstrations alone before the online loop"},
    "actor_init": {"type": "string", "enum": ["xavier", "pytorch"], "default": "xavier", "description": "actor initialiser"},
    "critic_init": {"type": "string", "enum": ["xavier", "pytorch"], "default": "pytorch", "description": "critic initialiser"}
  }
})json";

namespace {

[[noreturn]] void bad_config(const std::string& what) { throw Error(SIGLAB_E_BAD_CONFIG, "sac config: " + what); }

template <class T>
T read(const nlohmann::json& j, const char* key, T fallback) {
  if (!j.contains(key)) return fallback;
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    bad_config(std::string(key) + " has the wrong type");
  }
}

nn::Init read_init(const nlohmann::json& j, const char* key, nn::Init fallback) {
  if (!j.contains(key)) return fallback;
  const std::string s = read<std::string>(j, key, "");
  if (s == "xavier") return nn::Init::xavier_uniform;
  if (s == "pytorch") return nn::Init::pytorch_default;
  bad_config(std::string(key) + " must be \"xavier\" or \"pytorch\"");
}

std::span<const float> column(const float* p, uint32_t n) { return {p, n}; }

}  // namespace

SacConfig SacConfig::from_json(const nlohmann::json& j) {
  if (!j.is_object()) bad_config("not an object");
  static const std::set<std::string> known = {
      "hidden", "actor_lr", "critic_lr", "alpha_lr", "gamma", "tau", "alpha", "auto_alpha",
      "target_entropy", "batch_size", "target_update_interval", "critic_grad_clip",
      "actor_grad_clip", "mcac", "use_demos", "pretrain_updates", "actor_init", "critic_init"};
  for (const auto& [key, value] : j.items())
    if (!known.count(key)) bad_config("unknown key \"" + key + "\"");
  SacConfig c;
  c.hidden = read(j, "hidden", c.hidden);
  if (c.hidden.empty()) bad_config("hidden needs at least one layer");
  for (int h : c.hidden)
    if (h <= 0 || h > 65536) bad_config("hidden widths must be in 1..65536");
  c.actor_lr = read(j, "actor_lr", c.actor_lr);
  c.critic_lr = read(j, "critic_lr", c.critic_lr);
  c.alpha_lr = read(j, "alpha_lr", c.alpha_lr);
  c.gamma = read(j, "gamma", c.gamma);
  c.tau = read(j, "tau", c.tau);
  c.alpha = read(j, "alpha", c.alpha);
  c.auto_alpha = read(j, "auto_alpha", c.auto_alpha);
  if (j.contains("target_entropy")) c.target_entropy = read(j, "target_entropy", 0.0f);
  c.batch_size = read(j, "batch_size", c.batch_size);
  c.target_update_interval = read(j, "target_update_interval", c.target_update_interval);
  c.critic_grad_clip = read(j, "critic_grad_clip", c.critic_grad_clip);
  c.actor_grad_clip = read(j, "actor_grad_clip", c.actor_grad_clip);
  c.mcac = read(j, "mcac", c.mcac);
  c.use_demos = read(j, "use_demos", c.use_demos);
  c.pretrain_updates = read(j, "pretrain_updates", c.pretrain_updates);
  c.actor_init = read_init(j, "actor_init", c.actor_init);
  c.critic_init = read_init(j, "critic_init", c.critic_init);
  if (!(c.gamma >= 0 && c.gamma <= 1)) bad_config("gamma must be in [0, 1]");
  if (!(c.tau >= 0 && c.tau <= 1)) bad_config("tau must be in [0, 1]");
  if (!(c.actor_lr >= 0 && c.critic_lr >= 0 && c.alpha_lr >= 0)) bad_config("learning rates must be >= 0");
  if (!(c.alpha >= 0)) bad_config("alpha must be >= 0");
  if (c.auto_alpha && !(c.alpha > 0)) bad_config("auto_alpha needs alpha > 0 (its initial value)");
  if (c.batch_size == 0) bad_config("batch_size must be >= 1");
  if (c.target_update_interval == 0) bad_config("target_update_interval must be >= 1");
  if (!(c.critic_grad_clip >= 0 && c.actor_grad_clip >= 0)) bad_config("gradient clips must be >= 0");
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
  for (int i = 0; i < 2; ++i) {
    critics_[i] = nn::QFunction(obs_dim, act_dim, config.hidden);
    critics_[i].net().init(config.critic_init, rng_);
    targets_[i] = critics_[i];
    critic_opts_[i] = nn::Adam(critics_[i].net().params().size(), nn::AdamOptions{config.critic_lr});
  }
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
  if (b.n == 0 || b.seq_len != 1 || static_cast<int>(b.obs_dim) != obs_dim_ ||
      static_cast<int>(b.act_dim) != act_dim_ || !b.obs || !b.act || !b.reward || !b.next_obs || !b.mask)
    throw Error(SIGLAB_E_INVALID_ARGUMENT, "sac update: batch with missing arrays or the wrong dims");
  if (config_.mcac && !b.mc_return)
    throw Error(SIGLAB_E_INVALID_ARGUMENT, "sac update: mcac needs mc_return in the batch");
}

void Sac::compute_target(const siglab_batch& b) {
  const int n = static_cast<int>(b.n);
  // a' ~ pi(s') with the current actor, then the soft value of the target critics.
  const ConstMatMap head = actor_.forward(actor_ws_, nn::batch_view(b.next_obs, obs_dim_, n));
  head_.sample(head, rng_);
  const ConstMatMap next_obs = nn::batch_view(b.next_obs, obs_dim_, n);
  next_value_.resize(1, n);
  MatMap v = next_value_.map();
  const ConstMatMap q1 = targets_[0].forward(target_ws_[0], next_obs, head_.action());
  const ConstMatMap q2 = targets_[1].forward(target_ws_[1], next_obs, head_.action());
  v = q1.cwiseMin(q2) - alpha_ * head_.log_prob();
  y_.resize(1, n);
  rl::critic_target(column(b.reward, b.n), column(b.mask, b.n), {next_value_.data(), b.n},
                    config_.mcac ? column(b.mc_return, b.n) : std::span<const float>{},
                    rl::TargetOptions{config_.gamma, config_.mcac}, {y_.data(), b.n});
}

Sac::CriticLoss Sac::critic_loss(const siglab_batch& b) {
  const int n = static_cast<int>(b.n);
  const ConstMatMap obs = nn::batch_view(b.obs, obs_dim_, n), act = nn::batch_view(b.act, act_dim_, n);
  const ConstMatMap y = y_.cmap();
  dq_.resize(1, n);
  double loss = 0.0, q_sum = 0.0;
  for (int i = 0; i < 2; ++i) {
    const ConstMatMap q = critics_[i].forward(critic_ws_[i], obs, act);
    MatMap dq = dq_.map();
    dq = q - y;
    loss += static_cast<double>(dq.squaredNorm()) / n;
    q_sum += static_cast<double>(q.sum());
    // d/dq of mean (q - y)^2
    dq *= 2.0f / static_cast<float>(n);
    critics_[i].backward_params(critic_ws_[i], dq_.cmap(), nn::GradMode::overwrite);
  }
  return {loss, q_sum / (2.0 * n)};
}

Sac::ActorLoss Sac::actor_loss(const siglab_batch& b, const ConstMatMap* eps) {
  const int n = static_cast<int>(b.n);
  const ConstMatMap obs = nn::batch_view(b.obs, obs_dim_, n);
  const ConstMatMap head = actor_.forward(actor_ws_, obs);
  if (eps) head_.sample_with(head, *eps);
  else head_.sample(head, rng_);
  const ConstMatMap q1 = critics_[0].forward(critic_ws_[0], obs, head_.action());
  const ConstMatMap q2 = critics_[1].forward(critic_ws_[1], obs, head_.action());
  const ConstMatMap logp = head_.log_prob();
  const double loss = (static_cast<double>(alpha_) * logp.cast<double>().sum() -
                       q1.cwiseMin(q2).cast<double>().sum()) / n;
  // dL/dq_i = -1/n where Q_i is the minimum (Q1 on ties), 0 elsewhere.
  d_action_.resize(act_dim_, n);
  dq_.resize(1, n);
  const float inv_n = 1.0f / static_cast<float>(n);
  const auto q1_min = (q1.array() <= q2.array()).cast<float>();
  dq_.map() = (-inv_n * q1_min).matrix();
  d_action_.map() = critics_[0].backward_action(critic_ws_[0], dq_.cmap());
  dq_.map() = (-inv_n * (1.0f - q1_min)).matrix();
  d_action_.map() += critics_[1].backward_action(critic_ws_[1], dq_.cmap());
  d_logp_.resize(1, n);
  d_logp_.map().setConstant(alpha_ * inv_n);
  d_head_.resize(2 * act_dim_, n);
  head_.backward(d_action_.cmap(), d_logp_.cmap(), d_head_.map());
  actor_.backward(actor_ws_, d_head_.cmap(), nn::GradMode::overwrite, nullptr);
  return {loss, static_cast<double>(logp.cast<double>().sum()) / n};
}

void Sac::update(const siglab_batch& b, const siglab_batch* /*demos*/, int64_t /*timestep*/) {
  check_batch(b);
  compute_target(b);

  const CriticLoss c = critic_loss(b);
  if (!std::isfinite(c.loss)) throw Error(SIGLAB_E_NUMERIC, "sac: critic loss diverged (NaN/Inf)");
  if (config_.critic_grad_clip > 0)
    nn::clip_grad_norm({critics_[0].net().grads(), critics_[1].net().grads()}, config_.critic_grad_clip);
  for (int i = 0; i < 2; ++i) critic_opts_[i].step(critics_[i].net().params(), critics_[i].net().grads());

  const ActorLoss a = actor_loss(b);
  if (!std::isfinite(a.loss)) throw Error(SIGLAB_E_NUMERIC, "sac: actor loss diverged (NaN/Inf)");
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
  if (updates_ % config_.target_update_interval == 0)
    for (int i = 0; i < 2; ++i) nn::soft_update(targets_[i].net().params(), critics_[i].net().params(), config_.tau);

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
  auto& self = const_cast<Sac&>(*this);  // the Adam accessors are non-const; nothing is modified
  nn::save_params(w, actor_);
  for (int i = 0; i < 2; ++i) {
    nn::save_params(w, critics_[i].net());
    nn::save_params(w, targets_[i].net());
  }
  nn::save_adam(w, self.actor_opt_);
  for (int i = 0; i < 2; ++i) nn::save_adam(w, self.critic_opts_[i]);
  w.put_array(std::span<const float>(log_alpha_));
  nn::save_adam(w, self.alpha_opt_);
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
    for (int i = 0; i < 2; ++i) {
      nn::load_params(r, next.critics_[i].net());
      nn::load_params(r, next.targets_[i].net());
    }
    nn::load_adam(r, next.actor_opt_);
    for (int i = 0; i < 2; ++i) nn::load_adam(r, next.critic_opts_[i]);
    r.get_array(std::span<float>(next.log_alpha_));
    nn::load_adam(r, next.alpha_opt_);
    next.alpha_ = r.get<float>();
    next.updates_ = r.get<int64_t>();
    nn::load_rng(r, next.rng_);
    if (!r.done()) throw std::runtime_error("trailing bytes");
    *this = std::move(next);
  } catch (const std::runtime_error& e) {
    throw Error(SIGLAB_E_INVALID_ARGUMENT, std::string("sac load_state: ") + e.what());
  }
}

}  // namespace siglab::algorithms
