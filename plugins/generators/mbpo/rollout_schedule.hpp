// MBPO's rollout length as a function of the epoch (official mbpo.py `_set_rollout_length`):
// schedule = [start_epoch, end_epoch, min_length, max_length]; min_length up to start_epoch, then
// linear, reaching max_length at end_epoch and staying there; truncated to an integer.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

namespace siglab::mbpo {

inline uint32_t rollout_length(const std::array<int64_t, 4>& schedule, int64_t epoch) {
  const auto [start, end, min_len, max_len] = schedule;
  if (epoch <= start || end <= start) return uint32_t(epoch <= start ? min_len : max_len);
  const double dx = std::min(1.0, double(epoch - start) / double(end - start));
  return uint32_t(dx * double(max_len - min_len) + double(min_len));
}

}  // namespace siglab::mbpo
