// siglab SDK: C++ views of the host callbacks (samplers, policies, sinks). Errors the host
// returns become sdk::Error so plugin code can let them propagate to the boundary; the message
// carries the host's reason where its table has a last_error (ABI 1.3).
#pragma once

#include <siglab/sdk/types.hpp>

namespace siglab::sdk {

// Whether a host callback table holds `member` set: its struct_size covers the field (the ABI's
// rule for fields a later minor version appended) and the pointer is not NULL.
template <class T, class M>
bool holds(const T* table, M T::*member) {
  const auto* base = reinterpret_cast<const char*>(table);
  const size_t offset = size_t(reinterpret_cast<const char*>(&(table->*member)) - base);
  return table->struct_size >= offset + sizeof(M) && table->*member != nullptr;
}

inline void check_host(siglab_status status, const char* what, const char* why = nullptr) {
  if (status != SIGLAB_OK)
    throw Error(status, std::string("host callback failed: ") + what + (why && *why ? std::string(": ") + why : ""));
}

// check_host with the table's own reason for the failure, when it offers one.
template <class T>
void check_call(const T* table, siglab_status status, const char* what) {
  if (status == SIGLAB_OK) return;
  check_host(status, what, holds(table, &T::last_error) ? table->last_error(table->context) : nullptr);
}

class Sampler {
 public:
  explicit Sampler(const siglab_sampler* s) : s_(s) {}
  // n samples of seq_len steps; the pointers stay valid until the next call of this sampler.
  siglab_batch sample(uint32_t n, uint32_t seq_len = 1) const {
    siglab_batch b{};
    b.struct_size = sizeof(b);
    check_call(s_, s_->sample(s_->context, n, seq_len, &b), "sampler.sample");
    return b;
  }
  // min(n, size()) different transitions (seq_len 1). A host older than ABI 1.2 has no such
  // call: the batch then comes from sample() and may repeat rows.
  siglab_batch sample_distinct(uint32_t n) const {
    if (!holds(s_, &siglab_sampler::sample_distinct)) return sample(n);
    siglab_batch b{};
    b.struct_size = sizeof(b);
    check_call(s_, s_->sample_distinct(s_->context, n, &b), "sampler.sample_distinct");
    return b;
  }
  // Whether the host reads its buffer in order (ABI 1.3).
  bool can_read() const { return holds(s_, &siglab_sampler::read); }
  // n stored transitions in insertion order from the first-oldest one (first = 0: the oldest still
  // stored; first = size() - n: the most recent n). first + n > size() is refused by the host
  // (SIGLAB_E_INVALID_ARGUMENT); a host without the call throws SIGLAB_E_UNSUPPORTED.
  siglab_batch read(uint64_t first, uint32_t n) const {
    if (!can_read())
      throw Error(SIGLAB_E_UNSUPPORTED,
                  "sampler.read: this host cannot read its buffer in order (it is older than ABI 1.3)");
    siglab_batch b{};
    b.struct_size = sizeof(b);
    check_call(s_, s_->read(s_->context, first, n, &b), "sampler.read");
    return b;
  }
  uint64_t size() const { return s_->size(s_->context); }

 private:
  const siglab_sampler* s_;
};

class Policy {
 public:
  explicit Policy(const siglab_policy* p) : p_(p) {}
  void act(const float* obs, uint32_t n, uint32_t obs_dim, bool deterministic, float* act,
           uint32_t act_dim) const {
    check_call(p_, p_->act(p_->context, obs, n, obs_dim, deterministic ? 1 : 0, act, act_dim), "policy.act");
  }

 private:
  const siglab_policy* p_;
};

class TransitionSink {
 public:
  explicit TransitionSink(const siglab_transition_sink* s) : s_(s) {}
  // One call per trajectory, in time order.
  void append(const siglab_batch& trajectory) const {
    check_call(s_, s_->append(s_->context, &trajectory), "sink.append");
  }

 private:
  const siglab_transition_sink* s_;
};

// A generated trajectory as one sink append takes it: the generator's own arrays (n steps, row-
// major) and the columns every imagined step shares (no Monte Carlo return, not a demonstration,
// imagined, valid), kept here for up to the longest trajectory seen.
class ImaginedTrajectory {
 public:
  ImaginedTrajectory(uint32_t obs_dim, uint32_t act_dim) : obs_dim_(obs_dim), act_dim_(act_dim) {}
  // Grows the shared columns to `steps` (never shrinks: the steady state allocates nothing).
  void reserve(uint32_t steps) {
    if (steps <= nan_.size()) return;
    nan_.assign(steps, std::numeric_limits<float>::quiet_NaN());
    zero_.assign(steps, 0);
    one_.assign(steps, 1);
  }
  // The batch view of n steps; valid while the arrays are and until the next reserve().
  siglab_batch view(uint32_t n, const float* obs, const float* act, const float* reward, const float* next_obs,
                    const float* mask) {
    reserve(n);
    siglab_batch t{};
    t.struct_size = sizeof(t);
    t.n = n;
    t.seq_len = 1;
    t.obs_dim = obs_dim_;
    t.act_dim = act_dim_;
    t.obs = obs;
    t.act = act;
    t.reward = reward;
    t.next_obs = next_obs;
    t.mask = mask;
    t.mc_return = nan_.data();
    t.is_demo = zero_.data();
    t.is_imagined = one_.data();
    t.valid = one_.data();
    return t;
  }

 private:
  uint32_t obs_dim_, act_dim_;
  std::vector<float> nan_;
  std::vector<uint8_t> zero_, one_;
};

}  // namespace siglab::sdk
