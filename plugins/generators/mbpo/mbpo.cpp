#include "mbpo.hpp"

#include "rollout_schedule.hpp"

#include <siglab/nn/checkpoint.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

namespace siglab::mbpo {

const char* const Mbpo::config_schema = kMbpoConfigSchema;

namespace {

constexpr uint32_t kMagic = 0x4f50424d;  // "MBPO"
constexpr uint32_t kStateVersion = 1;

EnsembleOptions ensemble_options(const MbpoConfig& c, const sdk::EnvSpec& spec) {
  EnsembleOptions o;
  o.in = int(spec.obs_dim + spec.act_dim);
  o.out = int(spec.obs_dim) + 1;
  o.hidden = c.hidden;
  o.members = int(c.members);
  o.weight_decay = c.weight_decay;
  o.lr = c.lr;
  o.bound_penalty = c.bound_penalty;
  return o;
}

RolloutTask rollout_task(const sdk::EnvSpec& spec, const MbpoConfig& c) {
  RolloutTask t;
  t.clip_to_bounds = c.clip_to_bounds;
  t.obs_dim = int(spec.obs_dim);
  t.act_dim = int(spec.act_dim);
  t.reward_levels = spec.reward_levels;
  t.level_terminal = spec.level_terminal;
  if (spec.has_obs_bounds()) {
    t.obs_low = spec.obs_low;
    t.obs_high = spec.obs_high;
  }
  return t;
}

// Out of line: inlined into save_state, GCC 12 misreads the first insert into the writer's empty
// vector as an overflow (-Wstringop-overflow).
[[gnu::noinline]] void write_header(nn::ByteWriter& w) { w.put(std::array<uint32_t, 2>{kMagic, kStateVersion}); }

}  // namespace

Mbpo::Mbpo(const sdk::Context& ctx) : Mbpo(MbpoConfig::from_json(ctx.config()), ctx.env_spec(), ctx.seed(), ctx.host()) {}

Mbpo::Mbpo(const MbpoConfig& config, const sdk::EnvSpec& spec, uint64_t seed, const siglab_host* host)
    : config_(config), obs_dim_(int(spec.obs_dim)), act_dim_(int(spec.act_dim)), host_(host), rng_(seed),
      ensemble_(ensemble_options(config, spec), rng_), rollout_(rollout_task(spec, config)),
      trajectory_(spec.obs_dim, spec.act_dim) {
  const uint32_t max_length = uint32_t(config.rollout_schedule[3]);
  for (uint32_t h = 1; h <= max_length; ++h) {
    char key[40];
    std::snprintf(key, sizeof key, "mbpo/disagreement/h%02u", h);
    disagreement_keys_.emplace_back(key);
  }
}

int64_t Mbpo::env_steps(int64_t timestep) const {
  const int64_t n = host_.env_steps();
  return n >= 0 ? n : timestep;  // a host before ABI 1.3: timesteps (equal until interaction is cut)
}

uint32_t Mbpo::rollout_length() const {
  return mbpo::rollout_length(config_.rollout_schedule, env_steps(last_timestep_) / int64_t(config_.epoch_length));
}

void Mbpo::read_real(const sdk::Sampler& real) {
  const uint64_t n = real.size();
  const int od = obs_dim_, ad = act_dim_, in = od + ad, out = od + 1;
  std::vector<float> x(size_t(n) * in), y(size_t(n) * out);
  auto take = [&](const siglab_batch& b, uint64_t at) {
    for (uint32_t k = 0; k < b.n; ++k) {
      const size_t i = size_t(at + k);
      std::copy_n(b.obs + size_t(k) * od, od, &x[i * in]);
      std::copy_n(b.act + size_t(k) * ad, ad, &x[i * in + od]);
      for (int d = 0; d < od; ++d) y[i * out + d] = b.next_obs[size_t(k) * od + d] - b.obs[size_t(k) * od + d];
      y[i * out + od] = b.reward[k];
    }
  };
  const bool in_order = real.can_read();
  if (in_order) {
    constexpr uint64_t kChunk = 65536;
    for (uint64_t first = 0; first < n; first += kChunk) take(real.read(first, uint32_t(std::min(kChunk, n - first))), first);
  } else {
    // A host before ABI 1.3: every stored transition once, in random order.
    take(real.sample_distinct(uint32_t(n)), 0);
  }
  uint64_t held = std::min<uint64_t>(uint64_t(double(n) * config_.holdout_ratio), config_.max_holdout);
  if (held >= n) held = 0;
  std::vector<uint64_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (config_.holdout == HoldoutKind::random) {
    for (uint64_t i = n; i > 1; --i) std::swap(order[i - 1], order[rng_.below(i)]);
  } else if (!in_order) {
    throw sdk::Error(SIGLAB_E_UNSUPPORTED, "mbpo config: holdout \"recent\" needs a host that reads its real buffer in "
                                           "order (ABI 1.3 sampler.read); this host cannot");
  } else {
    std::rotate(order.begin(), order.end() - int64_t(held), order.end());  // the newest `held` first
  }
  auto gather = [&](uint64_t from, uint64_t to, std::vector<float>& gx, std::vector<float>& gy) {
    gx.resize(size_t(to - from) * in);
    gy.resize(size_t(to - from) * out);
    for (uint64_t k = from; k < to; ++k) {
      std::copy_n(&x[size_t(order[k]) * in], in, &gx[size_t(k - from) * in]);
      std::copy_n(&y[size_t(order[k]) * out], out, &gy[size_t(k - from) * out]);
    }
  };
  gather(0, held, hold_x_, hold_y_);
  gather(held, n, x_, y_);
}

void Mbpo::train(const sdk::Sampler& real, int64_t timestep) {
  last_timestep_ = timestep;
  // By the timestep itself, so a resumed run retrains at the same ones; the first call always
  // trains, so rollouts start with the policy's updates.
  if (retrains_ > 0 && timestep % config_.train_every != 0) return;
  if (real.size() < 2) return;
  read_real(real);
  TrainingOptions o;
  o.batch_size = config_.batch_size;
  o.patience = config_.patience;
  o.improvement = config_.improvement;
  o.max_epochs = config_.max_epochs;
  o.elites = int(config_.elites);
  last_ = train_ensemble(ensemble_, scaler_, x_, y_, hold_x_, hold_y_, o, rng_);
  elites_ = last_.elites;
  ++retrains_;
  rollout_due_ = true;
  host_.report("mbpo/holdout_mse", last_.elite_mse);
  host_.report("mbpo/train_nll", last_.train_nll);
  host_.report("mbpo/epochs", double(last_.epochs));
  host_.report("mbpo/train_rows", double(y_.size() / size_t(obs_dim_ + 1)));
  host_.report("mbpo/holdout_rows", double(hold_y_.size() / size_t(obs_dim_ + 1)));
}

sdk::Advice Mbpo::advise(int64_t timestep) {
  last_timestep_ = timestep;
  sdk::Advice a;
  const uint32_t length = rollout_length();
  a.horizon = length;
  a.sample_ratio = retrains_ > 0 ? 1.0f - config_.real_ratio : 0.0f;
  a.switch_ready = false;  // MBPO keeps interacting at the full rate
  a.model_loss = retrains_ > 0 ? last_.elite_mse : std::numeric_limits<double>::quiet_NaN();
  a.loss_mean = std::numeric_limits<double>::quiet_NaN();  // MBPO keeps no running loss statistics
  a.loss_std = std::numeric_limits<double>::quiet_NaN();
  a.updates_per_step = config_.updates_per_step;
  // Official _reallocate_model_pool: retain_epochs x (rollouts per epoch) x rollout length.
  a.imagined_capacity = uint64_t(config_.retain_epochs) * config_.rollouts_per_step * config_.epoch_length *
                        std::max<uint32_t>(length, 1);
  return a;
}

void Mbpo::imagine(const sdk::Sampler& starts, const sdk::Policy& policy, const sdk::TransitionSink& sink,
                   int64_t timestep) {
  last_timestep_ = timestep;
  if (!rollout_due_) return;
  rollout_due_ = false;
  const uint32_t length = rollout_length();
  const uint64_t total = uint64_t(config_.rollouts_per_step) * config_.train_every;
  rollout_stats_ = RolloutStats{};
  const ActFn act = [&](const float* obs, uint32_t n, float* a) {
    policy.act(obs, n, uint32_t(obs_dim_), false, a, uint32_t(act_dim_));
  };
  const AppendFn append = [&](const TrajectoryOut& t) {
    sink.append(trajectory_.view(t.n, t.obs, t.act, t.reward, t.next_obs, t.mask));
  };
  for (uint64_t done = 0; done < total;) {
    const uint32_t n = uint32_t(std::min<uint64_t>(config_.rollout_chunk, total - done));
    const siglab_batch b = starts.sample(n);  // uniform over the real buffer, with replacement (official)
    rollout_.run(ensemble_, scaler_, elites_, b.obs, b.n, length, config_.deterministic, config_.max_disagreement, act,
                 append, rng_, rollout_stats_);
    done += n;
  }
  const RolloutStats& s = rollout_stats_;
  const double starts_n = double(std::max<int64_t>(s.starts, 1));
  host_.report("mbpo/rollout_length", double(length));
  host_.report("mbpo/mean_rollout_length", double(s.transitions) / starts_n);
  host_.report("mbpo/imagined", double(s.transitions));
  host_.report("mbpo/terminal_rate", double(s.terminal) / starts_n);
  host_.report("mbpo/cut_disagreement", double(s.cut_disagreement) / starts_n);
  host_.report("mbpo/cut_invalid", double(s.cut_invalid) / starts_n);
  host_.report("mbpo/clipped", double(s.clipped) / double(std::max<int64_t>(s.transitions, 1)));
  double sum = 0.0;
  int64_t alive = 0;
  for (size_t h = 0; h < s.alive.size() && h < disagreement_keys_.size(); ++h) {
    if (s.alive[h] == 0) continue;
    host_.report(disagreement_keys_[h].c_str(), s.disagreement_sum[h] / double(s.alive[h]));
    sum += s.disagreement_sum[h];
    alive += s.alive[h];
  }
  if (alive > 0) host_.report("mbpo/disagreement", sum / double(alive));
}

std::vector<uint8_t> Mbpo::save_state() const {
  nn::ByteWriter w;
  write_header(w);
  ensemble_.save(w);
  scaler_.save(w);
  w.put<uint32_t>(uint32_t(elites_.size()));
  for (int e : elites_) w.put<int32_t>(e);
  w.put(retrains_);
  w.put(last_timestep_);
  w.put<uint8_t>(rollout_due_);
  w.put(last_.epochs);
  w.put(last_.train_nll);
  w.put(last_.elite_mse);
  w.put_array(std::span<const double>(last_.holdout_mse));
  nn::save_rng(w, rng_);
  return w.take();
}

void Mbpo::load_state(std::span<const uint8_t> bytes) {
  nn::ByteReader r(bytes);
  const auto head = r.get<std::array<uint32_t, 2>>();
  if (head[0] != kMagic) throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "mbpo state: not an MBPO state");
  if (head[1] != kStateVersion) throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "mbpo state: another version");
  ensemble_.load(r);
  scaler_.load(r);
  elites_.resize(r.get<uint32_t>());
  for (int& e : elites_) e = r.get<int32_t>();
  retrains_ = r.get<int64_t>();
  last_timestep_ = r.get<int64_t>();
  rollout_due_ = r.get<uint8_t>() != 0;
  last_.epochs = r.get<uint32_t>();
  last_.train_nll = r.get<double>();
  last_.elite_mse = r.get<double>();
  last_.holdout_mse.assign(size_t(ensemble_.members()), 0.0);
  r.get_array(std::span<double>(last_.holdout_mse));
  nn::load_rng(r, rng_);
  last_.elites = elites_;
  if (!r.done()) throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "mbpo state: bytes left over");
}

}  // namespace siglab::mbpo
