#include "sig.hpp"

#include <siglab/nn/checkpoint.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace siglab::sig {

const char* const Sig::config_schema = kSigConfigSchema;

namespace {

SsgOptions ssg_options(const SigConfig& c, const sdk::EnvSpec& spec) {
  SsgOptions o;
  o.rim = c.rim;
  o.reward_levels = spec.reward_levels;
  o.rim_weights = c.rim_weights;
  o.hidden = c.hidden;
  o.sim_lr = c.sim_lr;
  o.avm_lr = c.avm_lr;
  o.rim_lr = c.rim_lr;
  o.use_avm = c.use_avm;
  o.std_floor = c.std_floor;
  o.standardize_delta = c.standardize_delta;
  return o;
}

SiiOptions sii_options(const SigConfig& c, const sdk::EnvSpec& spec) {
  SiiOptions o;
  o.h_env = c.horizon > 0 ? uint32_t(c.horizon) : spec.horizon;
  o.r_max = c.r_max;
  o.eps = c.eps;
  o.tau = c.tau;
  o.k_consecutive = c.k_consecutive;
  o.loss_window = c.loss_window;
  return o;
}

constexpr uint32_t kMagic = 0x31474953;  // "SIG1"

}  // namespace

Sig::Sig(const sdk::Context& ctx) : Sig(SigConfig::from_json(ctx.config()), ctx.env_spec(), ctx.seed(), ctx.host()) {}

Sig::Sig(const SigConfig& config, const sdk::EnvSpec& spec, uint64_t seed, const siglab_host* host)
    : config_(config), obs_dim_(int(spec.obs_dim)), act_dim_(int(spec.act_dim)), host_(host), rng_(seed),
      ssg_(ssg_options(config, spec), int(spec.obs_dim), int(spec.act_dim), rng_), sii_(sii_options(config, spec)),
      filter_(config.rim, spec.reward_levels, spec.level_terminal,
              config.rim == RimKind::levels ? config.rim_confidence : config.eps0),
      imaginer_(int(spec.obs_dim), int(spec.act_dim), config.uncertain),
      holdout_(config.holdout, int(spec.obs_dim), int(spec.act_dim)), keys_(spec.reward_levels.size()),
      levels_(spec.reward_levels) {
  imaginer_.set_bounds(spec.obs_low, spec.obs_high, config.obs_bounds);
}

void Sig::train(const sdk::Sampler& real, int64_t timestep) {
  // Every train_every timesteps (by the timestep itself, so a resumed run skips the same ones);
  // the first call always trains, so l0 and the imagination horizon exist from the start.
  if (updates_ > 0 && timestep % config_.train_every != 0) return;
  // l0 is measured on distinct transitions: a batch drawn with replacement from the few hundred
  // the buffer holds at the first update would repeat a third of its rows.
  const siglab_batch drawn = updates_ == 0 ? real.sample_distinct(config_.batch_size) : real.sample(config_.batch_size);
  const siglab_batch b = holdout_.split(drawn);
  if (b.n == 0) return;  // every row held out (a tiny buffer): nothing to train on this timestep
  last_ = ssg_.update(b);
  ++updates_;
  // What the schedules read: L_ssg, or it without L_A (schedule_loss). l0 is its first value.
  const double scheduled =
      config_.schedule_loss == ScheduleLoss::l_ssg ? last_.l_ssg() : last_.l_ssg() - last_.l_a;
  if (sii_.observe(scheduled)) {
    const nlohmann::json payload = {{"l0", scheduled},           {"l_s", last_.l_s},
                                    {"l_a", last_.l_a},          {"l_r", last_.l_r},
                                    {"batch", b.n},              {"rim", config_.rim == RimKind::levels ? "levels" : "l1"},
                                    {"levels", levels_},
                                    {"schedule_loss", config_.schedule_loss == ScheduleLoss::l_ssg ? "l_ssg" : "without_l_a"}};
    host_.event("l0", payload.dump());
  }
  host_.report("sig/l_s", last_.l_s);
  if (config_.use_avm) host_.report("sig/l_a", last_.l_a);
  host_.report("sig/l_r", last_.l_r);
  if (config_.rim == RimKind::levels) host_.report("sig/rim_ce", last_.rim_objective);
  host_.report("sig/l_sa", last_.l_sa());
  host_.report("sig/l_ssg", last_.l_ssg());
  // RIM on the held-out slice, as per-timestep counts (period mean x log_every = period count):
  // recall of level i = correct / heldout, precision = correct / predicted (view v_sig_levels).
  const LevelCounts& held = holdout_.evaluate(ssg_, filter_);
  for (size_t i = 0; i < keys_.truth.size(); ++i) {
    host_.report(keys_.truth[i].c_str(), double(held.truth[i]));
    host_.report(keys_.predicted[i].c_str(), double(held.predicted[i]));
    host_.report(keys_.correct[i].c_str(), double(held.correct[i]));
  }
  if (!keys_.truth.empty()) host_.report("sig/heldout_uncertain", double(held.uncertain));
}

sdk::Advice Sig::advise(int64_t /*timestep*/) {
  sdk::Advice a;
  a.horizon = sii_.horizon();
  a.sample_ratio = sii_.ratio();
  a.switch_ready = sii_.switch_ready();
  a.model_loss = updates_ > 0 ? sii_.last_loss() : std::numeric_limits<double>::quiet_NaN();
  a.loss_mean = sii_.mean();
  a.loss_std = sii_.stddev();
  if (updates_ > 0) {
    host_.report("sig/mu", a.loss_mean);
    host_.report("sig/sigma", a.loss_std);
    host_.report("sig/h_sig", a.horizon);
    host_.report("sig/r_sig", a.sample_ratio);
    host_.report("sig/streak", double(sii_.streak()));
  }
  return a;
}

void Sig::imagine(const sdk::Sampler& starts, const sdk::Policy& policy, const sdk::TransitionSink& sink,
                  int64_t /*timestep*/) {
  ImagineCounts c;
  bool ran = false;
  // B trajectories every B timesteps: the paper's one per timestep on average, batched.
  if (++pending_ >= config_.imagine_batch) {
    pending_ = 0;
    const uint32_t h = sii_.horizon();
    if (updates_ > 0 && h > 0) {
      const siglab_batch s = starts.sample(config_.imagine_batch);
      starts_.assign(s.obs, s.obs + size_t(s.n) * obs_dim_);
      c = imaginer_.run(ssg_, filter_, starts_.data(), s.n, h, policy, sink);
      ran = true;
    }
  }
  totals_.trajectories += c.trajectories;
  totals_.transitions += c.transitions;
  totals_.rejected_uncertain += c.rejected_uncertain;
  totals_.rejected_nonfinite += c.rejected_nonfinite;
  totals_.truncated_uncertain += c.truncated_uncertain;
  totals_.terminal += c.terminal;
  totals_.rejected_out_of_bounds += c.rejected_out_of_bounds;
  totals_.truncated_out_of_bounds += c.truncated_out_of_bounds;
  totals_.clipped_steps += c.clipped_steps;
  // Per-timestep counts: the host's period mean times log_every is the period's count.
  host_.report("sig/imagined_trajectories", double(c.trajectories));
  host_.report("sig/imagined_transitions", double(c.transitions));
  host_.report("sig/rejected_uncertain", double(c.rejected_uncertain));
  host_.report("sig/rejected_nonfinite", double(c.rejected_nonfinite));
  host_.report("sig/truncated_uncertain", double(c.truncated_uncertain));
  host_.report("sig/terminal", double(c.terminal));
  host_.report("sig/rejected_out_of_bounds", double(c.rejected_out_of_bounds));
  host_.report("sig/truncated_out_of_bounds", double(c.truncated_out_of_bounds));
  host_.report("sig/clipped_steps", double(c.clipped_steps));
  // Imagined steps per reward level (0 on a timestep without imagination).
  const std::vector<int64_t>& levels = imaginer_.level_steps();
  for (size_t i = 0; i < keys_.imagined.size(); ++i)
    host_.report(keys_.imagined[i].c_str(), ran && i < levels.size() ? double(levels[i]) : 0.0);
}

std::vector<uint8_t> Sig::save_state() const {
  nn::ByteWriter w;
  w.put(kMagic);
  w.put<int32_t>(obs_dim_);
  w.put<int32_t>(act_dim_);
  const_cast<Ssg&>(ssg_).save(w);  // the Adam accessors are non-const; nothing is modified
  sii_.save(w);
  w.put(last_);
  w.put(totals_);
  w.put(updates_);
  w.put(pending_);
  nn::save_rng(w, rng_);
  return w.take();
}

void Sig::load_state(std::span<const uint8_t> bytes) {
  try {
    nn::ByteReader r(bytes);
    if (r.get<uint32_t>() != kMagic) throw std::runtime_error("not a SIG state");
    if (r.get<int32_t>() != obs_dim_ || r.get<int32_t>() != act_dim_)
      throw std::runtime_error("state of a task with other dimensions");
    // Read into a copy so a failed load leaves this instance as it was.
    Sig next = *this;
    next.ssg_.load(r);
    next.sii_.load(r);
    next.last_ = r.get<SsgLosses>();
    next.totals_ = r.get<ImagineCounts>();
    next.updates_ = r.get<int64_t>();
    next.pending_ = r.get<uint32_t>();
    nn::load_rng(r, next.rng_);
    if (!r.done()) throw std::runtime_error("trailing bytes");
    *this = std::move(next);
  } catch (const std::runtime_error& e) {
    throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, std::string("sig load_state: ") + e.what());
  }
}

}  // namespace siglab::sig
