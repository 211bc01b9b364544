// The replay buffers are allocated whole: a capacity this machine cannot hold is named before it
// is allocated, with its size, instead of ending in std::bad_alloc (or the OOM killer) later.
#pragma once

#include <cstdint>
#include <string>

namespace siglab::run {

// Why a real buffer of real_capacity and an imagined one of imagined_capacity transitions (of
// obs_dim / act_dim) need more than 80% of this machine's memory, naming the larger of the two by
// real_name or imagined_name (a config key, a generator's advice field); "" when they fit.
std::string buffer_memory_problem(uint32_t obs_dim, uint32_t act_dim, double real_capacity, double imagined_capacity,
                                  const std::string& real_name, const std::string& imagined_name);

}  // namespace siglab::run
