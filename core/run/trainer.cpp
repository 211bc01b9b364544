#include "run/trainer.hpp"

#include "rl/replay_buffer.hpp"
#include "run/demonstrations.hpp"
#include "run/schedule.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace siglab::run {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Host callbacks handed to generators. Each keeps its own batch storage: a sampler's pointers
// stay valid until its next call, as the ABI promises.
struct SamplerContext {
  const rl::ReplayBuffer* buffer;
  sdk::Rng* rng;
  rl::BatchStorage storage;
};

siglab_status sample_cb(void* ctx, uint32_t n, uint32_t seq_len, siglab_batch* out) {
  auto* c = static_cast<SamplerContext*>(ctx);
  if (c->buffer->size() == 0 || out == nullptr || n == 0) return SIGLAB_E_BAD_STATE;
  seq_len = std::max<uint32_t>(seq_len, 1);
  c->storage.resize(n, seq_len, c->buffer->obs_dim(), c->buffer->act_dim());
  c->buffer->sample_into(*c->rng, n, seq_len, c->storage, 0);
  const uint32_t caller_size = out->struct_size;
  sdk::write_sized(out, c->storage.view());
  out->struct_size = caller_size;
  return SIGLAB_OK;
}
uint64_t size_cb(void* ctx) { return static_cast<SamplerContext*>(ctx)->buffer->size(); }

siglab_status sample_distinct_cb(void* ctx, uint32_t n, siglab_batch* out) {
  auto* c = static_cast<SamplerContext*>(ctx);
  if (c->buffer->size() == 0 || out == nullptr || n == 0) return SIGLAB_E_BAD_STATE;
  const uint32_t m = uint32_t(std::min<uint64_t>(n, c->buffer->size()));
  c->storage.resize(m, 1, c->buffer->obs_dim(), c->buffer->act_dim());
  c->buffer->sample_distinct_into(*c->rng, m, c->storage, 0);
  const uint32_t caller_size = out->struct_size;
  sdk::write_sized(out, c->storage.view());
  out->struct_size = caller_size;
  return SIGLAB_OK;
}

struct PolicyContext {
  plugin::AlgorithmInstance* algorithm;
  std::string error;  // the algorithm's message when a generator's policy call failed
};

siglab_status policy_cb(void* ctx, const float* obs, uint32_t n, uint32_t /*obs_dim*/, int32_t deterministic,
                        float* act, uint32_t /*act_dim*/) {
  auto* c = static_cast<PolicyContext*>(ctx);
  try {
    c->algorithm->act(obs, n, deterministic != 0, act);
    return SIGLAB_OK;
  } catch (const std::exception& e) {
    c->error = e.what();
    return SIGLAB_E_INTERNAL;
  }
}

struct SinkContext {
  rl::ReplayBuffer* imagined;
  int64_t appended = 0;  // transitions in the current log period
};

siglab_status append_cb(void* ctx, const siglab_batch* t) {
  auto* c = static_cast<SinkContext*>(ctx);
  if (t == nullptr || t->seq_len > 1 || t->obs_dim != c->imagined->obs_dim() || t->act_dim != c->imagined->act_dim())
    return SIGLAB_E_INVALID_ARGUMENT;
  for (uint32_t i = 0; i < t->n; ++i) {
    if (!std::isfinite(t->reward[i])) return SIGLAB_E_NUMERIC;
    c->imagined->add(t->obs + size_t(i) * t->obs_dim, t->act + size_t(i) * t->act_dim, t->reward[i],
                     t->next_obs + size_t(i) * t->obs_dim, t->mask ? t->mask[i] : 1.0f, false, true);
  }
  const bool terminal = t->n > 0 && t->mask && t->mask[t->n - 1] == 0.0f;
  c->imagined->end_episode(terminal, -1.0);  // imagined data has no Monte Carlo return
  c->appended += t->n;
  return SIGLAB_OK;
}

}  // namespace

RunSeeds RunSeeds::derive(uint64_t run_seed) {
  sdk::Rng root(run_seed);
  RunSeeds s{};
  s.env = root.derive(1);
  s.eval_env = root.derive(2);
  s.algorithm = root.derive(3);
  s.generator = root.derive(4);
  s.trainer = root.derive(5);
  return s;
}

struct Trainer::State {
  const RunConfig& config;
  const TrainerConfig& tc;
  RunParts parts;
  db::RunWriter& writer;
  MetricAccumulator& metrics;
  const std::atomic<bool>* stop;
  std::function<void(const Progress&)> on_progress;

  const sdk::EnvSpec& spec;
  const siglab_algorithm_info info;
  sdk::Rng rng;              // random actions, replay sampling, episode seeds
  uint64_t eval_seed_base;   // evaluation episodes never depend on the training RNG
  rl::ReplayBuffer real;
  rl::ReplayBuffer imagined;
  InteractionSchedule schedule;
  rl::BatchStorage batch, demo_batch;

  SamplerContext real_sampler_ctx, start_sampler_ctx;
  PolicyContext policy_ctx;
  SinkContext sink_ctx;
  siglab_sampler real_sampler{}, start_sampler{};
  siglab_policy policy{};
  siglab_transition_sink sink{};

  // The episode in progress.
  std::vector<float> obs, next_obs, act, env_act;
  double episode_return = 0.0;
  int64_t episode_length = 0;

  int64_t env_steps = 0;
  int64_t eval_round = 0;
  std::optional<double> eval_return, eval_success;
  siglab_advice advice{};
  double period_env_s = 0, period_generator_train_s = 0, period_imagine_s = 0, period_update_s = 0,
         period_eval_s = 0;
  Clock::time_point start = Clock::now();

  State(const RunConfig& c, RunParts p, db::RunWriter& w, MetricAccumulator& m, const std::atomic<bool>* st,
        std::function<void(const Progress&)> prog)
      : config(c), tc(c.trainer), parts(p), writer(w), metrics(m), stop(st), on_progress(std::move(prog)),
        spec(p.env.spec()), info(p.algorithm.info()), rng(RunSeeds::derive(c.seed).trainer),
        eval_seed_base(RunSeeds::derive(c.seed).eval_env),
        real(spec.obs_dim, spec.act_dim, size_t(c.trainer.replay_capacity)),
        imagined(spec.obs_dim, spec.act_dim, size_t(c.trainer.imagined_capacity)), schedule(c.trainer.schedule),
        obs(spec.obs_dim), next_obs(spec.obs_dim), act(spec.act_dim), env_act(spec.act_dim) {
    real_sampler_ctx = {&real, &rng, {}};
    start_sampler_ctx = {&real, &rng, {}};
    sink_ctx = {&imagined, 0};
    real_sampler = {sizeof(siglab_sampler), &real_sampler_ctx, &sample_cb, &size_cb, &sample_distinct_cb};
    start_sampler = {sizeof(siglab_sampler), &start_sampler_ctx, &sample_cb, &size_cb, &sample_distinct_cb};
    policy_ctx = {&parts.algorithm, {}};
    policy = {sizeof(siglab_policy), &policy_ctx, &policy_cb};
    sink = {sizeof(siglab_transition_sink), &sink_ctx, &append_cb};
    advice.struct_size = sizeof(advice);
  }

  bool stopped() const { return stop && stop->load(std::memory_order_relaxed); }

  // One demonstrator episode on the training env; kept (flagged demo) only if it succeeds.
  void collect_demo_episode() {
    const DemoEpisode e = run_demo_episode(parts.env, rng.derive(0xde30));
    writer.episode(0, 0, db::EpisodeKind::Demo, e.ret, e.length, e.success);
    if (!e.success) return;
    for (int64_t i = 0; i < e.length; ++i)
      real.add(&e.obs[i * spec.obs_dim], &e.act[i * spec.act_dim], e.reward[i], &e.next_obs[i * spec.obs_dim], e.mask[i],
               true, false);
    real.end_episode(e.terminal, tc.gamma);
  }

  void collect_demos() {
    if (!info.wants_demos) return;
    if (!spec.has_demonstrator)
      throw std::runtime_error("the algorithm wants demonstrations but the env has no scripted demonstrator");
    int64_t kept = 0;
    for (int64_t e = 0; e < tc.demo_episodes && !stopped(); ++e) {
      const size_t before = real.size();
      collect_demo_episode();
      kept += real.size() > before;
    }
    real.protect_stored();
    nlohmann::json payload = {{"episodes", tc.demo_episodes}, {"kept", kept}, {"transitions", real.size()}};
    writer.event(0, 0, "demos", payload.dump());
    writer.flush(0);
    if (kept == 0 && tc.demo_episodes > 0)
      throw std::runtime_error("no demonstration episode succeeded (" + std::to_string(tc.demo_episodes) + " tried)");
  }

  void pretrain() {
    if (info.pretrain_updates == 0 || info.batch_size == 0 || real.size() == 0) return;
    for (uint32_t i = 0; i < info.pretrain_updates && !stopped(); ++i) update(0, /*use_imagined=*/false);
    log_period(0);
  }

  void fill_batch(bool use_imagined) {
    const uint32_t n = info.batch_size;
    uint32_t n_imagined = 0;
    if (use_imagined && imagined.size() > 0)
      n_imagined = std::min<uint32_t>(n, uint32_t(std::lround(std::clamp(advice.sample_ratio, 0.0f, 1.0f) * n)));
    batch.resize(n, info.seq_len, spec.obs_dim, spec.act_dim);
    real.sample_into(rng, n - n_imagined, info.seq_len, batch, 0);
    if (n_imagined > 0) imagined.sample_into(rng, n_imagined, info.seq_len, batch, n - n_imagined);
    metrics.add("batch/imagined_fraction", double(n_imagined) / n);
  }

  void update(int64_t t, bool use_imagined) {
    fill_batch(use_imagined);
    const siglab_batch b = batch.view();
    siglab_batch d{};
    const siglab_batch* demos = nullptr;
    if (info.demo_batch_size > 0 && real.demo_count() > 0) {
      demo_batch.resize(info.demo_batch_size, 1, spec.obs_dim, spec.act_dim);
      real.sample_demos_into(rng, info.demo_batch_size, demo_batch, 0);
      d = demo_batch.view();
      demos = &d;
    }
    parts.algorithm.update(b, demos, t);
  }

  void new_episode() {
    parts.env.reset(rng.derive(0xe9), obs.data());
    episode_return = 0.0;
    episode_length = 0;
  }

  void interact(int64_t t) {
    const auto t0 = Clock::now();
    if (!info.wants_demos && t <= tc.random_steps) {
      for (auto& x : act) x = float(rng.uniform(-1.0, 1.0));
    } else {
      parts.algorithm.act(obs.data(), 1, false, act.data());
    }
    to_env_units(spec, act.data(), env_act.data());
    const siglab_step_result res = parts.env.step(env_act.data(), next_obs.data());
    ++env_steps;
    ++episode_length;
    episode_return += res.reward;
    real.add(obs.data(), act.data(), res.reward, next_obs.data(), res.terminated ? 0.0f : 1.0f, false, false);
    // The host enforces the spec's horizon too, so a plugin that forgets to truncate cannot run on.
    const bool truncated = res.truncated || episode_length >= int64_t(spec.horizon);
    if (res.terminated || truncated) {
      real.end_episode(res.terminated, tc.gamma);
      writer.episode(t, env_steps, db::EpisodeKind::Train, episode_return, episode_length, res.success);
      new_episode();
    } else {
      obs = next_obs;
    }
    period_env_s += seconds_since(t0);
  }

  void run_generator(int64_t t) {
    if (!parts.generator || real.size() == 0) return;
    auto t0 = Clock::now();
    parts.generator->train(real_sampler, t);
    advice = parts.generator->advise(t);
    period_generator_train_s += seconds_since(t0);
    t0 = Clock::now();
    try {
      parts.generator->imagine(start_sampler, policy, sink, t);
    } catch (const std::exception& e) {
      // A failure inside the policy callback is the algorithm's: say so with its own message.
      if (!policy_ctx.error.empty()) throw std::runtime_error(std::string(e.what()) + "; the policy said: " + policy_ctx.error);
      throw;
    }
    period_imagine_s += seconds_since(t0);
  }

  // Events the plugins reported during this timestep, written at it.
  void write_plugin_events(int64_t t) {
    if (!metrics.has_events()) return;
    for (const auto& [kind, payload] : metrics.take_events()) writer.event(t, env_steps, kind, payload);
    writer.flush(env_steps);
  }

  void maybe_switch(int64_t t) {
    const bool ready = parts.generator && advice.switch_ready;
    if (!schedule.should_switch(t, ready)) return;
    schedule.switch_now(t);
    nlohmann::json payload = {{"mode", tc.schedule.mode}, {"f_less", tc.schedule.f_less}};
    if (parts.generator) {
      payload["model_loss"] = advice.model_loss;
      payload["loss_mean"] = advice.loss_mean;
      payload["loss_std"] = advice.loss_std;
    }
    writer.event(t, env_steps, "switch", payload.dump());
    writer.flush(env_steps);
  }

  void evaluate(int64_t t) {
    if (tc.eval_episodes == 0) return;
    const auto t0 = Clock::now();
    std::vector<float> o(spec.obs_dim), no(spec.obs_dim), a(spec.act_dim), ea(spec.act_dim);
    double sum_return = 0.0, sum_success = 0.0;
    for (int64_t e = 0; e < tc.eval_episodes; ++e) {
      // Round r, episode e: the same start states for every run with this seed, whatever it learned.
      parts.eval_env.reset(eval_seed_base + uint64_t(eval_round) * 1000003u + uint64_t(e), o.data());
      double ret = 0.0;
      int64_t length = 0;
      bool success = false;
      for (uint32_t step = 0; step < spec.horizon; ++step) {
        parts.algorithm.act(o.data(), 1, true, a.data());
        to_env_units(spec, a.data(), ea.data());
        const siglab_step_result res = parts.eval_env.step(ea.data(), no.data());
        ret += res.reward;
        ++length;
        success = success || res.success;
        if (res.terminated || res.truncated) break;
        o = no;
      }
      writer.episode(t, env_steps, db::EpisodeKind::Eval, ret, length, success);
      sum_return += ret;
      sum_success += success;
    }
    ++eval_round;
    eval_return = sum_return / double(tc.eval_episodes);
    eval_success = sum_success / double(tc.eval_episodes);
    period_eval_s += seconds_since(t0);
    writer.flush(env_steps);
  }

  void log_period(int64_t t) {
    metrics.add("buffer/real", double(real.size()));
    metrics.add("buffer/imagined", double(imagined.size()));
    metrics.add("interaction/rate", schedule.interaction_rate());
    if (parts.generator) metrics.add("imagined/appended", double(sink_ctx.appended));
    sink_ctx.appended = 0;
    for (const auto& [key, mean] : metrics.take_means()) writer.scalar(t, env_steps, key, mean);
    writer.timing(t, "env", period_env_s);
    writer.timing(t, "generator_train", period_generator_train_s);
    writer.timing(t, "imagine", period_imagine_s);
    writer.timing(t, "update", period_update_s);
    writer.timing(t, "eval", period_eval_s);
    period_env_s = period_generator_train_s = period_imagine_s = period_update_s = period_eval_s = 0;
    writer.flush(env_steps);
  }

  void progress(int64_t t) {
    if (!on_progress) return;
    Progress p;
    p.timestep = t;
    p.total_timesteps = tc.total_timesteps;
    p.env_steps = env_steps;
    p.eval_return = eval_return;
    p.eval_success = eval_success;
    p.seconds = seconds_since(start);
    on_progress(p);
  }

  Summary run() {
    collect_demos();
    pretrain();
    write_plugin_events(0);
    new_episode();
    const int64_t min_real = std::max<int64_t>({int64_t(info.batch_size), tc.learning_starts, 1});
    int64_t t = 0;
    bool interrupted = false;
    int64_t last_eval = -1;
    try {
    for (t = 1; t <= tc.total_timesteps; ++t) {
      if (stopped()) {
        interrupted = true;
        --t;
        break;
      }
      if (schedule.interacts()) interact(t);
      // The generator starts with the policy's updates (spec/sig.md amendments): before them its
      // models would fit a handful of transitions and l0 would measure that, not the task.
      const bool policy_updates = info.batch_size > 0 && int64_t(real.size()) >= min_real;
      if (policy_updates) run_generator(t);
      maybe_switch(t);
      if (policy_updates) {
        const auto t0 = Clock::now();
        update(t, parts.generator != nullptr);
        period_update_s += seconds_since(t0);
      }
      write_plugin_events(t);
      if (tc.eval_every > 0 && t % tc.eval_every == 0) {
        evaluate(t);
        last_eval = t;
      }
      if (t % tc.log_every == 0) log_period(t);
      if ((t & 63) == 0 || t == tc.total_timesteps) progress(t);
    }
    } catch (...) {
      // Keep what the failing period reported (the losses before a divergence matter most).
      try {
        log_period(t);  // the failing timestep never reached its own log point
      } catch (...) {
      }
      throw;
    }
    t = std::min(t, tc.total_timesteps);
    if (!interrupted && last_eval != t) evaluate(t);
    if (t % tc.log_every != 0) log_period(t);
    progress(t);
    Summary s;
    s.timesteps = t;
    s.env_steps = env_steps;
    s.switched_at = schedule.switched_at();
    s.eval_return = eval_return;
    s.eval_success = eval_success;
    s.interrupted = interrupted;
    return s;
  }
};

Trainer::Trainer(const RunConfig& config, RunParts parts, db::RunWriter& writer, MetricAccumulator& metrics,
                 const std::atomic<bool>* stop, std::function<void(const Progress&)> on_progress)
    : s_(std::make_unique<State>(config, parts, writer, metrics, stop, std::move(on_progress))) {}

Trainer::~Trainer() = default;

Summary Trainer::run() { return s_->run(); }

}  // namespace siglab::run
