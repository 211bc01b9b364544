// The host callbacks the trainer hands a generator: samplers over the real buffer, the
// algorithm's policy, and the sink into the imagined buffer. Each context keeps its own batch
// storage (a sampler's pointers stay valid until its next call, as the ABI promises) and why its
// last call failed, which the tables' last_error (ABI 1.3) hands to the generator.
#pragma once

#include <siglab/abi/batch.h>
#include <siglab/base/random.hpp>
#include <siglab/plugin/instances.hpp>
#include <siglab/rl/replay_buffer.hpp>

#include <cstdint>
#include <string>

namespace siglab::run {

struct SamplerContext {
  const rl::ReplayBuffer* buffer = nullptr;
  sdk::Rng* rng = nullptr;
  rl::BatchStorage storage;
  std::string error;  // why the last call failed; empty after a call that succeeded
};

struct PolicyContext {
  plugin::AlgorithmInstance* algorithm = nullptr;
  std::string error;  // the algorithm's message when the last act failed
};

struct SinkContext {
  rl::ReplayBuffer* imagined = nullptr;
  int64_t appended = 0;  // transitions in the current log period
  std::string error;     // why the last append was refused
};

// Tables over the contexts, which must outlive them (their context pointer is &c).
siglab_sampler sampler_table(SamplerContext& c);
siglab_policy policy_table(PolicyContext& c);
siglab_transition_sink sink_table(SinkContext& c);

}  // namespace siglab::run
