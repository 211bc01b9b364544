#include <siglab/sweep/run_key.hpp>

#include <cstdint>
#include <cstdio>

namespace siglab::sweep {

std::string run_key(const nlohmann::json& resolved_config) {
  using u128 = unsigned __int128;
  // FNV-1a 128-bit parameters (IETF draft-eastlake-fnv): offset basis and prime 2^88 + 0x13b.
  const u128 prime = (u128{1} << 88) | 0x13b;
  u128 h = (u128{0x6c62272e07bb0142ULL} << 64) | 0x62b821756295c58dULL;
  for (unsigned char c : resolved_config.dump()) {
    h ^= c;
    h *= prime;
  }
  char hex[33];
  std::snprintf(hex, sizeof hex, "%016llx%016llx", static_cast<unsigned long long>(h >> 64),
                static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace siglab::sweep
