// What SAC and TD3 (and so GQE, CQL and OEFD, built on them) share outside their update math: the
// config keys both take, the AlgorithmInfo those keys give, the batch check, and the framing of a
// checkpoint state (magic word, the task's dimensions, trailing bytes refused, a failed load
// leaving the instance as it was).
#pragma once

#include <siglab/base/bytes.hpp>
#include <siglab/sdk/config.hpp>
#include <siglab/sdk/types.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace siglab::algorithms {

// Joins string literals at compile time, so a schema built from shared pieces is still a constant
// (`config_schema` must be ready before any dynamic initialisation: GQE, CQL and OEFD extend it
// during theirs).
template <std::size_t... N>
constexpr std::array<char, (N + ...) - sizeof...(N) + 1> join_literals(const char (&... parts)[N]) {
  std::array<char, (N + ...) - sizeof...(N) + 1> out{};
  std::size_t at = 0;
  ((std::copy(parts, parts + N - 1, out.begin() + at), at += N - 1), ...);
  return out;
}

// The schema entries of the keys both take, with the same defaults:
//   join_literals(R"({"type": "object", ..., "properties": {)", kActorCriticSchemaKeys, R"(, ...}})")
inline constexpr char kActorCriticSchemaKeys[] = R"json(
    "hidden": {"type": "array", "items": {"type": "integer", "minimum": 1, "maximum": 4096}, "maxItems": 16, "default": [256, 256], "description": "hidden layer widths of actor and critics (ReLU)"},
    "actor_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of the actor"},
    "critic_lr": {"type": "number", "default": 0.0003, "minimum": 0, "description": "Adam learning rate of both critics"},
    "gamma": {"type": "number", "default": 0.99, "minimum": 0, "maximum": 1, "description": "discount"},
    "tau": {"type": "number", "default": 0.005, "minimum": 0, "maximum": 1, "description": "soft target update rate"},
    "batch_size": {"type": "integer", "default": 256, "minimum": 1, "maximum": 65536, "description": "transitions per update"},
    "critic_grad_clip": {"type": "number", "default": 0, "minimum": 0, "description": "max joint gradient norm of the critics; 0 disables"},
    "actor_grad_clip": {"type": "number", "default": 0, "minimum": 0, "description": "max gradient norm of the actor; 0 disables"},
    "mcac": {"type": "boolean", "default": false, "description": "Monte Carlo augmented targets y = max(y, G_t); also asks for demos"},
    "use_demos": {"type": "boolean", "default": false, "description": "seed the replay buffer with demonstrations (implied by mcac)"},
    "pretrain_updates": {"type": "integer", "default": 0, "minimum": 0, "maximum": 100000000, "description": "updates on demonstrations alone before the online loop"})json";

// Reads the shared keys into a config with these fields (SacConfig, Td3Config); their ranges are
// the schema's, which the reader checks.
template <class Config>
void read_actor_critic_keys(const sdk::ConfigReader& r, Config& c) {
  c.hidden = r.widths("hidden");
  r.read("actor_lr", c.actor_lr);
  r.read("critic_lr", c.critic_lr);
  r.read("gamma", c.gamma);
  r.read("tau", c.tau);
  r.read("batch_size", c.batch_size);
  r.read("critic_grad_clip", c.critic_grad_clip);
  r.read("actor_grad_clip", c.actor_grad_clip);
  r.read("mcac", c.mcac);
  r.read("use_demos", c.use_demos);
  r.read("pretrain_updates", c.pretrain_updates);
}

template <class Config>
sdk::AlgorithmInfo actor_critic_info(const Config& c, uint32_t seq_len) {
  sdk::AlgorithmInfo i;
  i.batch_size = c.batch_size;
  i.seq_len = seq_len;
  i.wants_demos = c.mcac || c.use_demos;
  i.pretrain_updates = c.pretrain_updates;
  i.mc_returns = c.mcac;
  return i;
}

// The arrays an update reads, the task's dimensions and the window length; mc_return with MCAC.
inline void check_actor_critic_batch(const siglab_batch& b, int obs_dim, int act_dim, uint32_t seq_len, bool mcac,
                                     const char* who) {
  if (b.n == 0 || b.seq_len != seq_len || static_cast<int>(b.obs_dim) != obs_dim ||
      static_cast<int>(b.act_dim) != act_dim || !b.obs || !b.act || !b.reward || !b.next_obs || !b.mask ||
      (b.seq_len > 1 && !b.valid))
    throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, std::string(who) + " update: batch with missing arrays or the wrong dims");
  if (mcac && !b.mc_return)
    throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, std::string(who) + " update: mcac needs mc_return in the batch");
}

// A state: magic, obs_dim, act_dim, then what body(w) writes.
template <class Body>
std::vector<uint8_t> save_framed_state(uint32_t magic, int obs_dim, int act_dim, Body&& body) {
  nn::ByteWriter w;
  w.put(magic);
  w.put<int32_t>(obs_dim);
  w.put<int32_t>(act_dim);
  body(w);
  return w.take();
}

// Checks the frame (a wrong magic: "not a <kind> state"), then body(r) reads into a copy of the
// instance and returns it, which replaces `self` only if every byte was read: a failed load leaves
// it as it was. Errors start with `who` (the plugin's name).
template <class Self, class Body>
void load_framed_state(Self& self, std::span<const uint8_t> bytes, uint32_t magic, const char* kind, int obs_dim,
                       int act_dim, const char* who, Body&& body) {
  try {
    nn::ByteReader r(bytes);
    if (r.get<uint32_t>() != magic) throw std::runtime_error(std::string("not a ") + kind + " state");
    if (r.get<int32_t>() != obs_dim || r.get<int32_t>() != act_dim)
      throw std::runtime_error("state of a task with other dimensions");
    Self next = body(r);
    if (!r.done()) throw std::runtime_error("trailing bytes");
    self = std::move(next);
  } catch (const std::runtime_error& e) {
    throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, std::string(who) + " load_state: " + e.what());
  }
}

}  // namespace siglab::algorithms
