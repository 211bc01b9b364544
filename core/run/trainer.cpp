#include <siglab/run/trainer.hpp>

#include <siglab/rl/replay_buffer.hpp>
#include <siglab/run/buffer_memory.hpp>
#include <siglab/run/demonstrations.hpp>
#include <siglab/run/divergence.hpp>
#include <siglab/run/host_callbacks.hpp>
#include <siglab/run/schedule.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <stdexcept>
#include <string_view>

namespace siglab::run {
namespace {

using Clock = std::chrono::steady_clock;

// A run failed by trainer.divergence_fails (thrown after the period that crossed is logged).
struct Diverged : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU seconds of this process (every thread of the run): unlike the phases' wall seconds, they do
// not grow when the machine is oversubscribed, so runs measured on a busy machine compare.
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// The most policy updates per timestep a generator may ask for (advice.updates_per_step, ABI 1.3):
// MBPO uses 20; a value beyond this is a generator's bug, not a setting.
constexpr uint32_t kMaxUpdatesPerStep = 1000;
// The largest imagined buffer a generator may ask for: trainer.imagined_capacity's own maximum.
constexpr uint64_t kMaxImaginedCapacity = 1000000000;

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
  const CheckpointPlan* plan;  // NULL: no checkpoints; reset when a plugin cannot save its state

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
  int64_t last_eval = -1;   // timestep of the last complete evaluation round
  int64_t last_logged = 0;  // timestep of the last complete log period
  int64_t checked_eval = -1;  // the last evaluation the switch-back guard has seen
  int64_t checkpointed_at = -1;
  std::optional<Checkpoint> resume_from;  // set by restore()
  std::optional<double> eval_return, eval_success;
  siglab_advice advice{};
  DivergenceWatch divergence;
  double max_abs_reward = 0.0;  // the largest |level|, or the largest |reward| seen on a levelless task
  double period_env_s = 0, period_generator_train_s = 0, period_imagine_s = 0, period_update_s = 0,
         period_eval_s = 0;
  Clock::time_point start = Clock::now();
  // Process CPU at the end of the last log period (in this process: after a resume, the first
  // period's cpu timing counts from the resume).
  double cpu_mark = process_cpu_seconds();

  State(const RunConfig& c, RunParts p, db::RunWriter& w, MetricAccumulator& m, const std::atomic<bool>* st,
        std::function<void(const Progress&)> prog, const CheckpointPlan* checkpoints)
      : config(c), tc(c.trainer), parts(p), writer(w), metrics(m), stop(st), on_progress(std::move(prog)),
        plan(checkpoints),
        spec(p.env.spec()), info(p.algorithm.info()), rng(RunSeeds::derive(c.seed).trainer),
        eval_seed_base(RunSeeds::derive(c.seed).eval_env),
        real(spec.obs_dim, spec.act_dim, size_t(c.trainer.replay_capacity)),
        imagined(spec.obs_dim, spec.act_dim, size_t(c.trainer.imagined_capacity)), schedule(c.trainer.schedule),
        obs(spec.obs_dim), next_obs(spec.obs_dim), act(spec.act_dim), env_act(spec.act_dim),
        divergence(c.trainer.divergence_factor) {
    for (float level : spec.reward_levels) max_abs_reward = std::max(max_abs_reward, double(std::fabs(level)));
    for (SamplerContext* c : {&real_sampler_ctx, &start_sampler_ctx}) {
      c->buffer = &real;
      c->rng = &rng;
    }
    sink_ctx.imagined = &imagined;
    policy_ctx.algorithm = &parts.algorithm;
    real_sampler = sampler_table(real_sampler_ctx);
    start_sampler = sampler_table(start_sampler_ctx);
    policy = policy_table(policy_ctx);
    sink = sink_table(sink_ctx);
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
    if (spec.reward_levels.empty()) max_abs_reward = std::max(max_abs_reward, double(std::fabs(res.reward)));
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
    apply_advice();
    period_generator_train_s += seconds_since(t0);
    t0 = Clock::now();
    try {
      parts.generator->imagine(start_sampler, policy, sink, t);
    } catch (const plugin::PluginError& e) {
      // A failure inside the policy callback is the algorithm's: say so with its own message. One
      // the sink refused is the generator's (its label leads the message): say what it sent. An
      // SDK generator's message has the reason already (through last_error); a C one's may not.
      const auto has = [&](const std::string& why) { return std::string_view(e.what()).find(why) != std::string_view::npos; };
      if (!policy_ctx.error.empty())
        throw std::runtime_error(has(policy_ctx.error) ? std::string(e.what())
                                                       : std::string(e.what()) + "; the policy said: " + policy_ctx.error);
      if (!sink_ctx.error.empty() && !has(sink_ctx.error))
        throw plugin::PluginError(std::string(e.what()) + "; the host's sink refused it: " + sink_ctx.error, e.status());
      throw;
    }
    period_imagine_s += seconds_since(t0);
  }

  // What the advice asks of the host (ABI 1.3): the updates per timestep, checked here, and the
  // imagined buffer's capacity, changed at once keeping the newest transitions.
  void apply_advice() {
    const std::string who = parts.generator->label() + ": advice.";
    if (advice.updates_per_step > kMaxUpdatesPerStep)
      throw plugin::PluginError(who + "updates_per_step is " + std::to_string(advice.updates_per_step) +
                                ", more than the host runs (at most " + std::to_string(kMaxUpdatesPerStep) + ")");
    const uint64_t capacity = advice.imagined_capacity;
    if (capacity == 0 || capacity == imagined.capacity()) return;
    if (capacity > kMaxImaginedCapacity)
      throw plugin::PluginError(who + "imagined_capacity is " + std::to_string(capacity) + ", more than the host keeps (at most " +
                                std::to_string(kMaxImaginedCapacity) + ")");
    const std::string memory = buffer_memory_problem(spec.obs_dim, spec.act_dim, double(real.capacity()), double(capacity),
                                                     "trainer.replay_capacity", who + "imagined_capacity");
    if (!memory.empty()) throw plugin::PluginError(memory);
    imagined.set_capacity(size_t(capacity));
  }

  // Policy updates this timestep: the generator's advice while one is attached, else 1.
  uint32_t updates_per_step() const { return parts.generator && advice.updates_per_step > 0 ? advice.updates_per_step : 1; }

  // Events the plugins reported during this timestep, written at it.
  void write_plugin_events(int64_t t) {
    if (!metrics.has_events()) return;
    for (const auto& [kind, payload] : metrics.take_events()) writer.event(t, env_steps, kind, payload);
    writer.flush(env_steps);
  }

  void maybe_switch(int64_t t) {
    const bool ready = parts.generator && advice.switch_ready;
    if (schedule.reduced()) {
      maybe_switch_back(t, ready);
      return;
    }
    if (!schedule.should_switch(t, ready)) return;
    schedule.switch_now(t, eval_success);
    nlohmann::json payload = {{"mode", tc.schedule.mode}, {"f_less", tc.schedule.f_less}};
    if (parts.generator) {
      payload["model_loss"] = advice.model_loss;
      payload["loss_mean"] = advice.loss_mean;
      payload["loss_std"] = advice.loss_std;
    }
    writer.event(t, env_steps, "switch", payload.dump());
    writer.flush(env_steps);
  }

  // The switch-back guard: an events row of kind switch_back with the reason; the interaction
  // rate is full again from the next timestep.
  void maybe_switch_back(int64_t t, bool ready) {
    std::optional<double> fresh;
    if (last_eval > checked_eval) fresh = eval_success;
    checked_eval = last_eval;
    const std::string why = schedule.should_switch_back(ready, fresh);
    if (why.empty()) return;
    schedule.switch_back();
    nlohmann::json payload = {{"reason", why}};
    if (eval_success) payload["eval_success"] = *eval_success;
    writer.event(t, env_steps, "switch_back", payload.dump());
    writer.flush(env_steps);
  }

  // One evaluation round. A stop inside it ends it within a step: false, nothing of the round
  // written and the eval env put back, so the round can be played again from a checkpoint.
  bool evaluate(int64_t t) {
    if (tc.eval_episodes == 0) return true;
    const auto t0 = Clock::now();
    std::vector<float> o(spec.obs_dim), no(spec.obs_dim), a(spec.act_dim), ea(spec.act_dim);
    // What a round may change (an algorithm may draw even when acting deterministically), kept so
    // that a round cut short can be played again exactly from a checkpoint.
    std::vector<uint8_t> eval_env_before, algorithm_before;
    if (plan) {
      try {
        eval_env_before = parts.eval_env.save_state();
        algorithm_before = parts.algorithm.save_state();
      } catch (const plugin::PluginError& e) {
        no_checkpoints(e);
      }
    }
    struct Played {
      double ret;
      int64_t length;
      bool success;
    };
    std::vector<Played> round;
    double sum_return = 0.0, sum_success = 0.0;
    for (int64_t e = 0; e < tc.eval_episodes; ++e) {
      // Round r, episode e: the same start states for every run with this seed, whatever it learned.
      parts.eval_env.reset(eval_seed_base + uint64_t(eval_round) * 1000003u + uint64_t(e), o.data());
      double ret = 0.0;
      int64_t length = 0;
      bool success = false;
      for (uint32_t step = 0; step < spec.horizon; ++step) {
        if (stopped()) {
          if (plan) {
            parts.eval_env.load_state(eval_env_before);
            parts.algorithm.load_state(algorithm_before);
          }
          period_eval_s += seconds_since(t0);
          return false;
        }
        parts.algorithm.act(o.data(), 1, true, a.data());
        to_env_units(spec, a.data(), ea.data());
        const siglab_step_result res = parts.eval_env.step(ea.data(), no.data());
        ret += res.reward;
        ++length;
        success = success || res.success;
        if (res.terminated || res.truncated) break;
        o = no;
      }
      round.push_back({ret, length, success});
      sum_return += ret;
      sum_success += success;
    }
    for (const Played& p : round) writer.episode(t, env_steps, db::EpisodeKind::Eval, p.ret, p.length, p.success);
    ++eval_round;
    last_eval = t;
    eval_return = sum_return / double(tc.eval_episodes);
    eval_success = sum_success / double(tc.eval_episodes);
    period_eval_s += seconds_since(t0);
    writer.flush(env_steps);
    return true;
  }

  void log_period(int64_t t) {
    metrics.add("buffer/real", double(real.size()));
    metrics.add("buffer/imagined", double(imagined.size()));
    metrics.add("interaction/rate", schedule.interaction_rate());
    if (parts.generator) {
      metrics.add("imagined/appended", double(sink_ctx.appended));
      metrics.add("generator/updates_per_step", double(updates_per_step()));
      metrics.add("buffer/imagined_capacity", double(imagined.capacity()));
    }
    sink_ctx.appended = 0;
    std::string diverged;
    for (const auto& [key, mean] : metrics.take_means()) {
      writer.scalar(t, env_steps, key, mean);
      if (const auto bound = divergence.crossed(key, mean, max_abs_reward, tc.gamma)) {
        const nlohmann::json payload = {{"key", key}, {"value", mean}, {"bound", *bound},
                                        {"factor", tc.divergence_factor}, {"max_abs_reward", max_abs_reward}};
        writer.event(t, env_steps, "divergence", payload.dump());
        if (diverged.empty())
          diverged = "the algorithm diverged: " + key + " averaged " + std::to_string(mean) + " over the period, beyond " +
                     std::to_string(*bound) + " (trainer.divergence_factor " + std::to_string(tc.divergence_factor) + ")";
      }
    }
    writer.timing(t, "env", period_env_s);
    writer.timing(t, "generator_train", period_generator_train_s);
    writer.timing(t, "imagine", period_imagine_s);
    writer.timing(t, "update", period_update_s);
    writer.timing(t, "eval", period_eval_s);
    const double cpu_now = process_cpu_seconds();
    writer.timing(t, "cpu", cpu_now - cpu_mark);  // not a phase: the period's CPU, all phases and the rest
    cpu_mark = cpu_now;
    period_env_s = period_generator_train_s = period_imagine_s = period_update_s = period_eval_s = 0;
    writer.flush(env_steps);
    if (!diverged.empty() && tc.divergence_fails) throw Diverged(diverged + "; trainer.divergence_fails is set");
  }

  // A plugin call that met NaN or Inf ends the run; the events table says so where SQL finds it
  // (failure_reason has the full message). Returns whether the failing period is still to be
  // logged (a divergence failure comes from log_period itself, after logging it).
  bool note_failure(int64_t t, const std::exception_ptr& failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const Diverged&) {
      return false;
    } catch (const plugin::PluginError& e) {
      if (e.status() == SIGLAB_E_NUMERIC) writer.event(t, env_steps, "nan_abort", nlohmann::json{{"message", e.what()}}.dump());
    } catch (...) {
    }
    return true;
  }

  // --- checkpoints ---------------------------------------------------------------------------

  static void put_bytes(nn::ByteWriter& w, const std::vector<uint8_t>& b) { w.put_array(std::span<const uint8_t>(b)); }
  static std::vector<uint8_t> get_bytes(nn::ByteReader& r) {
    std::vector<uint8_t> b(r.get<uint64_t>());
    for (auto& x : b) x = r.get<uint8_t>();
    return b;
  }
  static void put_optional(nn::ByteWriter& w, const std::optional<double>& v) {
    w.put<uint8_t>(v.has_value());
    w.put(v.value_or(0.0));
  }
  static std::optional<double> get_optional(nn::ByteReader& r) {
    const bool has = r.get<uint8_t>() != 0;
    const double v = r.get<double>();
    return has ? std::optional<double>(v) : std::nullopt;
  }

  // Everything that carries over from one timestep to the next; the plugins' own states last.
  std::vector<uint8_t> save_body() const {
    nn::ByteWriter w;
    w.put(env_steps);
    w.put(eval_round);
    w.put(last_eval);
    w.put(last_logged);
    w.put(checked_eval);
    put_optional(w, eval_return);
    put_optional(w, eval_success);
    w.put(advice.horizon);
    w.put(advice.sample_ratio);
    w.put(advice.switch_ready);
    w.put(advice.model_loss);
    w.put(advice.loss_mean);
    w.put(advice.loss_std);
    w.put(advice.imagined_capacity);
    w.put(advice.updates_per_step);
    w.put(rng);
    real.save(w);
    w.put<uint64_t>(imagined.capacity());  // a generator's advice may have changed it (format 2)
    imagined.save(w);
    schedule.save(w);
    metrics.save(w);
    w.put(sink_ctx.appended);
    w.put_array(std::span<const float>(obs));
    w.put(episode_return);
    w.put(episode_length);
    for (double s : {period_env_s, period_generator_train_s, period_imagine_s, period_update_s, period_eval_s}) w.put(s);
    put_bytes(w, parts.env.save_state());
    put_bytes(w, parts.eval_env.save_state());
    put_bytes(w, parts.algorithm.save_state());
    w.put<uint8_t>(parts.generator != nullptr);
    if (parts.generator) put_bytes(w, parts.generator->save_state());
    return w.take();
  }

  void load_body(const std::vector<uint8_t>& body) {
    nn::ByteReader r(body);
    env_steps = r.get<int64_t>();
    eval_round = r.get<int64_t>();
    last_eval = r.get<int64_t>();
    last_logged = r.get<int64_t>();
    checked_eval = r.get<int64_t>();
    eval_return = get_optional(r);
    eval_success = get_optional(r);
    advice.horizon = r.get<uint32_t>();
    advice.sample_ratio = r.get<float>();
    advice.switch_ready = r.get<uint32_t>();
    advice.model_loss = r.get<double>();
    advice.loss_mean = r.get<double>();
    advice.loss_std = r.get<double>();
    advice.imagined_capacity = r.get<uint64_t>();
    advice.updates_per_step = r.get<uint32_t>();
    rng = r.get<sdk::Rng>();
    real.load(r);
    const uint64_t imagined_capacity = r.get<uint64_t>();
    if (imagined_capacity == 0 || imagined_capacity > kMaxImaginedCapacity)
      throw std::runtime_error("imagined buffer capacity " + std::to_string(imagined_capacity) + " out of range");
    imagined.set_capacity(size_t(imagined_capacity));
    imagined.load(r);
    schedule.load(r);
    metrics.load(r);
    sink_ctx.appended = r.get<int64_t>();
    r.get_array(std::span<float>(obs));
    episode_return = r.get<double>();
    episode_length = r.get<int64_t>();
    for (double* s : {&period_env_s, &period_generator_train_s, &period_imagine_s, &period_update_s, &period_eval_s})
      *s = r.get<double>();
    parts.env.load_state(get_bytes(r));
    parts.eval_env.load_state(get_bytes(r));
    parts.algorithm.load_state(get_bytes(r));
    const bool has_generator = r.get<uint8_t>() != 0;
    if (has_generator != (parts.generator != nullptr))
      throw std::runtime_error(has_generator ? "it has a generator's state, this run has no generator"
                                             : "it has no generator's state, this run has a generator");
    if (parts.generator) parts.generator->load_state(get_bytes(r));
    if (!r.done()) throw std::runtime_error("bytes left over after the last state");
  }

  void restore(const Checkpoint& c, const std::string& path) {
    try {
      load_body(c.body);
    } catch (const std::exception& e) {
      throw CheckpointError(path + ": cannot load the checkpoint into this run: " + e.what());
    }
    resume_from = c;
    resume_from->body.clear();
  }

  // A plugin without save_state: the run goes on as before checkpoints existed, said once.
  void no_checkpoints(const plugin::PluginError& e) {
    std::fprintf(stderr, "siglab: this run cannot be checkpointed (%s); it runs without\n", e.what());
    plan = nullptr;
  }

  // Flushes the rows up to here, notes where they stand, and writes the file. A periodic one that
  // cannot be written is a warning (the run goes on; the previous checkpoint stays); the one a
  // stop asks for reports its failure the same way, since the run ends either way.
  void checkpoint(int64_t t, ResumePhase phase) {
    if (!plan) return;
    try {
      Checkpoint c;
      c.identity = plan->identity;
      c.timestep = t;
      c.env_steps = env_steps;
      c.phase = phase;
      c.marks = writer.flush_marks(env_steps);
      c.marks.scalars_through = last_logged;
      c.body = save_body();
      write_checkpoint(plan->path, c);
      checkpointed_at = t;
    } catch (const plugin::PluginError& e) {
      no_checkpoints(e);
    } catch (const CheckpointError& e) {
      std::fprintf(stderr, "siglab: checkpoint at timestep %lld not written: %s\n", (long long)t, e.what());
    }
  }

  // One timestep before its evaluation: interaction, the generator, the switch, the update.
  void train_step(int64_t t, int64_t min_real) {
    if (schedule.interacts()) interact(t);
    // The generator starts with the policy's updates (plugins/generators/sig/README.md): before them its
    // models would fit a handful of transitions and l0 would measure that, not the task.
    const bool policy_updates = info.batch_size > 0 && int64_t(real.size()) >= min_real;
    if (policy_updates) run_generator(t);
    maybe_switch(t);
    if (policy_updates) {
      const auto t0 = Clock::now();
      for (uint32_t i = updates_per_step(); i > 0; --i) update(t, parts.generator != nullptr);
      period_update_s += seconds_since(t0);
    }
    write_plugin_events(t);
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
    int64_t t = 1;
    bool eval_pending = false;  // resumed inside timestep t: only its evaluation round is left
    bool final_pending = false;  // resumed after the last timestep, before the final evaluation
    if (resume_from) {
      t = resume_from->timestep + (resume_from->phase == ResumePhase::AfterTimestep ? 1 : 0);
      eval_pending = resume_from->phase == ResumePhase::BeforeEval;
      final_pending = resume_from->phase == ResumePhase::FinalEval;
    } else {
      collect_demos();
      pretrain();
      write_plugin_events(0);
      new_episode();
    }
    // A stop during the demonstrations or the pretraining leaves nothing worth continuing.
    const bool resumable = resume_from || !stopped();
    const int64_t min_real = std::max<int64_t>({int64_t(info.batch_size), tc.learning_starts, 1});
    bool interrupted = false;
    ResumePhase phase = ResumePhase::AfterTimestep;
    try {
    for (; t <= tc.total_timesteps && !final_pending; ++t) {
      if (!eval_pending) {
        if (stopped()) {
          interrupted = true;
          --t;
          break;
        }
        train_step(t, min_real);
      }
      eval_pending = false;
      if (tc.eval_every > 0 && t % tc.eval_every == 0 && !evaluate(t)) {
        interrupted = true;
        phase = ResumePhase::BeforeEval;
        break;
      }
      if (t % tc.log_every == 0) {
        log_period(t);
        last_logged = t;
      }
      if ((t & 63) == 0 || t == tc.total_timesteps) progress(t);
      if (tc.checkpoint_every > 0 && t % tc.checkpoint_every == 0 && t < tc.total_timesteps)
        checkpoint(t, ResumePhase::AfterTimestep);
    }
    } catch (...) {
      // Keep what the failing period reported (the losses before a divergence matter most).
      try {
        if (note_failure(t, std::current_exception())) log_period(t);  // it never reached its own log point
      } catch (...) {
      }
      throw;
    }
    t = std::min(t, tc.total_timesteps);
    if (!interrupted && last_eval != t && !evaluate(t)) {
      interrupted = true;
      phase = ResumePhase::FinalEval;
    }
    // Taken before the partial period below is logged: a resume removes that partial period and
    // continues it from the checkpoint's sums.
    if (interrupted && resumable) checkpoint(t, phase);
    if (t % tc.log_every != 0) log_period(t);
    progress(t);
    Summary s;
    s.timesteps = t;
    s.env_steps = env_steps;
    s.switched_at = schedule.switched_at();
    s.eval_return = eval_return;
    s.eval_success = eval_success;
    s.interrupted = interrupted;
    s.checkpointed_at = checkpointed_at;
    return s;
  }
};

Trainer::Trainer(const RunConfig& config, RunParts parts, db::RunWriter& writer, MetricAccumulator& metrics,
                 const std::atomic<bool>* stop, std::function<void(const Progress&)> on_progress,
                 const CheckpointPlan* checkpoints)
    : s_(std::make_unique<State>(config, parts, writer, metrics, stop, std::move(on_progress), checkpoints)) {}

Trainer::~Trainer() = default;

void Trainer::restore(const Checkpoint& checkpoint, const std::string& path) { s_->restore(checkpoint, path); }

Summary Trainer::run() { return s_->run(); }

int64_t Trainer::env_steps() const { return s_->env_steps; }

}  // namespace siglab::run
