// Helpers for the nn tests: random matrices from sdk::Rng and the logical parameter indices of an
// Mlp (its flat vector also holds alignment padding, which has no gradient to check).
#pragma once

#include <siglab/nn/mlp.hpp>

#include <siglab/base/random.hpp>

#include <vector>

namespace siglab::test {

inline void fill_normal(nn::MatMap m, sdk::Rng& rng, double scale = 1.0) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i) m(i, j) = static_cast<float>(scale * rng.normal());
}

inline std::vector<std::size_t> mlp_param_indices(const nn::Mlp& net) {
  std::vector<std::size_t> v;
  for (const nn::Dense& l : net.layers()) {
    for (int j = 0; j < l.in; ++j)
      for (int i = 0; i < l.out; ++i) v.push_back(l.w_off + static_cast<std::size_t>(j) * l.ld + i);
    for (int i = 0; i < l.out; ++i) v.push_back(l.b_off + i);
  }
  return v;
}

// Every k-th entry of v (large networks: a spread-out subset keeps the test fast).
inline std::vector<std::size_t> every(const std::vector<std::size_t>& v, std::size_t k) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < v.size(); i += k) out.push_back(v[i]);
  return out;
}

}  // namespace siglab::test
