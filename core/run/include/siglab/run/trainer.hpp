// The trainer: the paper's Algorithm 1 over plugin instances. It owns the replay buffers, the
// interaction schedule and evaluation; it writes every row through the run's RunWriter.
#pragma once

#include <siglab/db/experiment_db.hpp>
#include <siglab/run/checkpoint.hpp>
#include <siglab/plugin/instances.hpp>
#include <siglab/run/metrics.hpp>
#include <siglab/run/run_config.hpp>

#include <atomic>
#include <functional>
#include <optional>

namespace siglab::run {

// The plugin instances one run uses. The env and eval_env are two instances of the same task.
struct RunParts {
  plugin::EnvInstance& env;
  plugin::EnvInstance& eval_env;
  plugin::AlgorithmInstance& algorithm;
  plugin::GeneratorInstance* generator;  // NULL: no generator
};

struct Progress {
  int64_t timestep = 0, total_timesteps = 0, env_steps = 0;
  std::optional<double> eval_return, eval_success;  // of the last evaluation
  double seconds = 0.0;                             // wall time since the loop started
};

struct Summary {
  int64_t timesteps = 0, env_steps = 0;
  int64_t switched_at = -1;  // -1: never switched
  std::optional<double> eval_return, eval_success;
  bool interrupted = false;
  int64_t checkpointed_at = -1;  // timestep of the last checkpoint this process wrote; -1: none
};

// Where and as what the trainer writes its checkpoints (trainer.checkpoint_every, and on a stop).
struct CheckpointPlan {
  std::string path;
  CheckpointIdentity identity;
};

// Seeds of a run's parts, all derived from the run seed so that one number reproduces a run.
struct RunSeeds {
  uint64_t env, eval_env, algorithm, generator, trainer;
  static RunSeeds derive(uint64_t run_seed);
};

class Trainer {
 public:
  // metrics: the accumulator the plugins' host services report into (shared with them).
  // stop: set by a signal handler; the loop ends at the next timestep (or evaluation step) as
  // interrupted, after a checkpoint when `checkpoints` is given.
  Trainer(const RunConfig& config, RunParts parts, db::RunWriter& writer, MetricAccumulator& metrics,
          const std::atomic<bool>* stop, std::function<void(const Progress&)> on_progress,
          const CheckpointPlan* checkpoints = nullptr);
  ~Trainer();
  // Loads a checkpoint (already checked against this run's identity) into the trainer and the
  // plugins; run() then continues where it was taken. CheckpointError naming the file.
  void restore(const Checkpoint& checkpoint, const std::string& path);
  Summary run();
  // Env steps taken so far: what a failed run records (the progress callback lags behind it).
  int64_t env_steps() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace siglab::run
