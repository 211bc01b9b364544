#include <siglab/run/buffer_memory.hpp>

#include <siglab/rl/replay_buffer.hpp>

#include <cstdio>
#include <unistd.h>

namespace siglab::run {

std::string buffer_memory_problem(uint32_t obs_dim, uint32_t act_dim, double real_capacity, double imagined_capacity,
                                  const std::string& real_name, const std::string& imagined_name) {
  const double physical = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGESIZE));
  if (!(physical > 0)) return {};
  const double real = rl::ReplayBuffer::bytes_for(obs_dim, act_dim, real_capacity);
  const double imagined = rl::ReplayBuffer::bytes_for(obs_dim, act_dim, imagined_capacity);
  if (real + imagined <= 0.8 * physical) return {};
  const auto gib = [](double b) {
    char s[32];
    std::snprintf(s, sizeof s, "%.1f GiB", b / (1024.0 * 1024.0 * 1024.0));
    return std::string(s);
  };
  return (real >= imagined ? real_name : imagined_name) + ": the replay buffers need " + gib(real + imagined) +
         " for this task (real " + gib(real) + ", imagined " + gib(imagined) + "), more than 80% of this machine's " +
         gib(physical);
}

}  // namespace siglab::run
