#include <siglab/run/session.hpp>

#include <nlohmann/json.hpp>

#include <siglab/run/buffer_memory.hpp>

#include <cstdio>

namespace siglab::run {

using nlohmann::json;

namespace {

void check_buffer_memory(const TrainerConfig& tc, const sdk::EnvSpec& spec) {
  const std::string why = buffer_memory_problem(spec.obs_dim, spec.act_dim, double(tc.replay_capacity),
                                                double(tc.imagined_capacity), "trainer.replay_capacity",
                                                "trainer.imagined_capacity");
  if (!why.empty()) throw ConfigError(why);
}

}  // namespace

void Session::log_cb(void*, int32_t level, const char* message) {
  static const char* names[] = {"debug", "info", "warning", "error"};
  if (level < SIGLAB_LOG_INFO) return;
  std::fprintf(stderr, "siglab: plugin %s: %s\n", names[level > 3 ? 3 : level], message ? message : "");
}

void Session::report_cb(void* ctx, const char* key, double value) {
  static_cast<Session*>(ctx)->metrics_.add_reported(key, value);
}

void Session::event_cb(void* ctx, const char* kind, const char* payload_json) {
  if (!siglab::sdk::valid_event_kind(kind)) {
    static_cast<Session*>(ctx)->metrics_.refuse(std::string("event kind \"") + (kind ? kind : "(null)") +
                                                "\" breaks the rule: 1 to 63 bytes of [a-z0-9_]");
    return;
  }
  // A payload that is not a JSON object is kept as a string inside one, never dropped.
  std::string payload = payload_json ? payload_json : "{}";
  if (!json::accept(payload) || !json::parse(payload).is_object()) payload = json({{"text", payload}}).dump();
  static_cast<Session*>(ctx)->metrics_.add_event(kind, payload);
}

int64_t Session::env_steps_cb(void* ctx) {
  const Trainer* trainer = static_cast<Session*>(ctx)->trainer_;
  return trainer ? trainer->env_steps() : -1;
}

Session::Session(RunConfig config, const plugin::Registry& registry) : config_(std::move(config)) {
  const auto& env_c = registry.find(SIGLAB_KIND_ENV, config_.env.name);
  const auto& algo_c = registry.find(SIGLAB_KIND_ALGORITHM, config_.algorithm.name);
  const plugin::Component* gen_c =
      config_.generator ? &registry.find(SIGLAB_KIND_GENERATOR, config_.generator->name) : nullptr;

  auto parse_schema = [](const plugin::Component& c) { return json::parse(c.schema()); };
  resolve_component_config(config_, "env", parse_schema(env_c));
  resolve_component_config(config_, "algorithm", parse_schema(algo_c));
  if (gen_c) resolve_component_config(config_, "generator", parse_schema(*gen_c));

  host_.struct_size = sizeof(host_);
  host_.abi_version = SIGLAB_ABI_VERSION;
  host_.context = this;
  host_.log = &log_cb;
  host_.report_scalar = &report_cb;
  host_.get_extension = nullptr;
  host_.report_event = &event_cb;
  host_.env_steps = &env_steps_cb;

  const RunSeeds seeds = RunSeeds::derive(config_.seed);
  env_.emplace(env_c, config_.env.config.dump(), seeds.env, &host_);
  check_buffer_memory(config_.trainer, env_->spec());
  eval_env_.emplace(env_c, config_.env.config.dump(), seeds.eval_env, &host_);
  algorithm_.emplace(algo_c, config_.algorithm.config.dump(), seeds.algorithm, &host_, env_->spec());
  if (gen_c) generator_.emplace(*gen_c, config_.generator->config.dump(), seeds.generator, &host_, env_->spec());

  // The task's default demo count where the config leaves it open; the stored config records it.
  if (config_.trainer.demo_episodes < 0) {
    const uint32_t declared = env_->spec().demo_episodes;
    config_.trainer.demo_episodes = declared > 0 ? declared : kDefaultDemoEpisodes;
    config_.resolved["trainer"]["demo_episodes"] = config_.trainer.demo_episodes;
  }
  if (algorithm_->info().wants_demos && !env_->spec().has_demonstrator)
    throw ConfigError("algorithm '" + config_.algorithm.name + "' wants demonstrations, but env '" +
                      config_.env.name + "' has no scripted demonstrator");
  if (algorithm_->info().wants_demos && config_.trainer.demo_episodes == 0)
    throw ConfigError("trainer.demo_episodes: algorithm '" + config_.algorithm.name +
                      "' wants demonstrations; set at least 1");
}

RunParts Session::parts() { return RunParts{*env_, *eval_env_, *algorithm_, generator_ ? &*generator_ : nullptr}; }

std::string Session::plugins_json() const {
  json list = json::array();
  auto add = [&](const plugin::Instance& i) {
    const auto& c = i.component();
    const auto& d = c.library->descriptor();
    list.push_back({{"kind", plugin::kind_name(c.kind())}, {"name", c.name()}, {"version", c.version()},
                    {"library", d.library_name ? d.library_name : ""},
                    {"library_version", d.library_version ? d.library_version : ""},
                    {"file", c.library->path()}, {"sha256", c.library->sha256()}});
  };
  add(*env_);
  add(*algorithm_);
  if (generator_) add(*generator_);
  return list.dump();
}

}  // namespace siglab::run
