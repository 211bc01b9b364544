// siglab nn: writing and reading networks and optimisers into checkpoint bytes. Sizes are stored
// and checked, so a state from a network of another shape is refused rather than misread.
#pragma once

#include <siglab/nn/adam.hpp>
#include <siglab/base/bytes.hpp>
#include <siglab/nn/mlp.hpp>

#include <siglab/base/random.hpp>

#include <array>
#include <cstring>
#include <type_traits>

namespace siglab::nn {

inline void save_params(ByteWriter& w, const Mlp& net) { w.put_array(net.params()); }
inline void load_params(ByteReader& r, Mlp& net) { r.get_array(net.params()); }

// sdk::Rng is trivially copyable and standard-layout (uint64_t[4], double, then the spare flag,
// whose low byte holds it). The first kRngBytes are the meaningful ones; checkpoints written
// before the flag became a full word (when the rest was padding) keep reading the same.
inline constexpr std::size_t kRngBytes = 4 * sizeof(uint64_t) + sizeof(double) + sizeof(bool);
static_assert(std::is_standard_layout_v<sdk::Rng> && sizeof(sdk::Rng) >= kRngBytes);

inline void save_rng(ByteWriter& w, const sdk::Rng& rng) {
  std::array<uint8_t, kRngBytes> bytes;
  std::memcpy(bytes.data(), &rng, kRngBytes);
  w.put(bytes);
}
inline void load_rng(ByteReader& r, sdk::Rng& rng) {
  const auto bytes = r.get<std::array<uint8_t, kRngBytes>>();
  std::memcpy(static_cast<void*>(&rng), bytes.data(), kRngBytes);
}

inline void save_adam(ByteWriter& w, const Adam& adam) {
  w.put<int64_t>(adam.steps());
  w.put_array(std::span<const float>(adam.first_moment()));
  w.put_array(std::span<const float>(adam.second_moment()));
}
inline void load_adam(ByteReader& r, Adam& adam) {
  adam.step_count() = r.get<int64_t>();
  r.get_array(std::span<float>(adam.first_moment()));
  r.get_array(std::span<float>(adam.second_moment()));
}

}  // namespace siglab::nn
