// Everything a run needs before its first database row: the config resolved against the plugins'
// schemas and every plugin instance created. Any problem here is the user's config or a plugin
// refusing it; it surfaces as ConfigError or PluginError before the database is touched.
#pragma once

#include <siglab/plugin/instances.hpp>
#include <siglab/plugin/registry.hpp>
#include <siglab/run/metrics.hpp>
#include <siglab/run/run_config.hpp>
#include <siglab/run/trainer.hpp>

#include <memory>
#include <optional>
#include <string>

namespace siglab::run {

// Demonstrator episodes when neither the config nor the task says how many.
inline constexpr int64_t kDefaultDemoEpisodes = 20;

class Session {
 public:
  Session(RunConfig config, const plugin::Registry& registry);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const RunConfig& config() const { return config_; }
  RunParts parts();
  MetricAccumulator& metrics() { return metrics_; }
  // The trainer that runs these parts, whose env steps the host's env_steps service reports (with
  // a resume's restored count); -1 to the plugins until one is attached.
  void attach(const Trainer& trainer) { trainer_ = &trainer; }
  // [{"kind","name","version","library","library_version","file","sha256"}, ...] for the runs row.
  std::string plugins_json() const;

 private:
  static void log_cb(void* ctx, int32_t level, const char* message);
  static void report_cb(void* ctx, const char* key, double value);
  static void event_cb(void* ctx, const char* kind, const char* payload_json);
  static int64_t env_steps_cb(void* ctx);

  RunConfig config_;
  MetricAccumulator metrics_;
  siglab_host host_{};
  const Trainer* trainer_ = nullptr;
  // Declared last: destroyed first, before the services they point to.
  std::optional<plugin::EnvInstance> env_, eval_env_;
  std::optional<plugin::AlgorithmInstance> algorithm_;
  std::optional<plugin::GeneratorInstance> generator_;
};

}  // namespace siglab::run
