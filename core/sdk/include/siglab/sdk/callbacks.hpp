// siglab SDK: C++ views of the host callbacks (samplers, policies, sinks). Errors the host
// returns become sdk::Error so plugin code can let them propagate to the boundary.
#pragma once

#include <siglab/sdk/types.hpp>

namespace siglab::sdk {

inline void check_host(siglab_status status, const char* what) {
  if (status != SIGLAB_OK) throw Error(status, std::string("host callback failed: ") + what);
}

class Sampler {
 public:
  explicit Sampler(const siglab_sampler* s) : s_(s) {}
  // n samples of seq_len steps; the pointers stay valid until the next sample() call.
  siglab_batch sample(uint32_t n, uint32_t seq_len = 1) const {
    siglab_batch b{};
    b.struct_size = sizeof(b);
    check_host(s_->sample(s_->context, n, seq_len, &b), "sampler.sample");
    return b;
  }
  // min(n, size()) different transitions (seq_len 1). A host older than ABI 1.2 has no such
  // call: the batch then comes from sample() and may repeat rows.
  siglab_batch sample_distinct(uint32_t n) const {
    if (s_->struct_size < offsetof(siglab_sampler, sample_distinct) + sizeof(s_->sample_distinct) ||
        s_->sample_distinct == nullptr)
      return sample(n);
    siglab_batch b{};
    b.struct_size = sizeof(b);
    check_host(s_->sample_distinct(s_->context, n, &b), "sampler.sample_distinct");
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
    check_host(p_->act(p_->context, obs, n, obs_dim, deterministic ? 1 : 0, act, act_dim), "policy.act");
  }

 private:
  const siglab_policy* p_;
};

class TransitionSink {
 public:
  explicit TransitionSink(const siglab_transition_sink* s) : s_(s) {}
  // One call per trajectory, in time order.
  void append(const siglab_batch& trajectory) const {
    check_host(s_->append(s_->context, &trajectory), "sink.append");
  }

 private:
  const siglab_transition_sink* s_;
};

}  // namespace siglab::sdk
