// siglab nn: writing and reading networks and optimisers into checkpoint bytes. Sizes are stored
// and checked, so a state from a network of another shape is refused rather than misread.
#pragma once

#include "nn/adam.hpp"
#include "nn/bytes.hpp"
#include "nn/mlp.hpp"

namespace siglab::nn {

inline void save_params(ByteWriter& w, const Mlp& net) { w.put_array(net.params()); }
inline void load_params(ByteReader& r, Mlp& net) { r.get_array(net.params()); }

inline void save_adam(ByteWriter& w, Adam& adam) {
  w.put<int64_t>(adam.step_count());
  w.put_array(std::span<const float>(adam.first_moment()));
  w.put_array(std::span<const float>(adam.second_moment()));
}
inline void load_adam(ByteReader& r, Adam& adam) {
  adam.step_count() = r.get<int64_t>();
  r.get_array(std::span<float>(adam.first_moment()));
  r.get_array(std::span<float>(adam.second_moment()));
}

}  // namespace siglab::nn
