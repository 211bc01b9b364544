// siglab SDK: what a component receives when it is created, and the host services it may call.
#pragma once

#include <siglab/sdk/types.hpp>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>

namespace siglab::sdk {

// Everything a component's constructor gets. Through the host, `config` is already validated
// against the component's schema with every default filled in; built directly (tests, other
// hosts) it may be "{}". Read it with sdk::ConfigReader (config.hpp), which takes a missing key's
// value from the schema, so the schema stays the one place a default is written.
class Context {
 public:
  explicit Context(const siglab_create_args& args)
      : host_(args.host), seed_(args.seed),
        config_(nlohmann::json::parse(args.config_json ? args.config_json : "{}")) {
    if (args.env_spec) env_spec_ = EnvSpec::from_view(*args.env_spec);
  }

  const nlohmann::json& config() const { return config_; }
  uint64_t seed() const { return seed_; }
  // The task's spec, for algorithms and generators. Throws for environments.
  const EnvSpec& env_spec() const {
    if (!env_spec_) throw Error(SIGLAB_E_BAD_STATE, "no env spec: this component is an environment");
    return *env_spec_;
  }
  const siglab_host* host() const { return host_; }

 private:
  const siglab_host* host_;
  uint64_t seed_;
  nlohmann::json config_;
  std::optional<EnvSpec> env_spec_;
};

// The host's services, bound once; cheap to copy. Safe to call with a NULL host (tests).
class Host {
 public:
  Host() = default;
  explicit Host(const siglab_host* host) : host_(host) {}

  void log(int32_t level, const std::string& message) const {
    if (host_ && host_->log) host_->log(host_->context, level, message.c_str());
  }
  // Scalars are averaged by the host over a log period; report every update. key: 1 to 63 bytes of
  // [a-z0-9_/.], else SIGLAB_E_INVALID_ARGUMENT (checked with or without a host).
  void report(const char* key, double value) const {
    if (!valid_scalar_key(key))
      throw Error(SIGLAB_E_INVALID_ARGUMENT, std::string("scalar key \"") + (key ? key : "(null)") +
                                                 "\" breaks the rule: 1 to 63 bytes of [a-z0-9_/.]");
    if (host_ && host_->report_scalar) host_->report_scalar(host_->context, key, value);
  }
  // A rare fact for the events table, at the current timestep; payload is a JSON object. kind: 1
  // to 63 bytes of [a-z0-9_].
  void event(const char* kind, const std::string& payload_json) const {
    if (!valid_event_kind(kind))
      throw Error(SIGLAB_E_INVALID_ARGUMENT, std::string("event kind \"") + (kind ? kind : "(null)") +
                                                 "\" breaks the rule: 1 to 63 bytes of [a-z0-9_]");
    if (host_ && host_->struct_size >= offsetof(siglab_host, report_event) + sizeof(host_->report_event) &&
        host_->report_event)
      host_->report_event(host_->context, kind, payload_json.c_str());
  }
  // Environment steps taken so far in this run (ABI 1.3): the timestep counts the trainer's loop,
  // this the real env's steps, fewer once interaction is reduced. -1 from a host older than 1.3,
  // without a host, or while the host has no run to count.
  int64_t env_steps() const {
    if (host_ && host_->struct_size >= offsetof(siglab_host, env_steps) + sizeof(host_->env_steps) &&
        host_->env_steps)
      return host_->env_steps(host_->context);
    return -1;
  }

 private:
  const siglab_host* host_ = nullptr;
};

}  // namespace siglab::sdk
