#include "bootstrap_rows.hpp"

#include <algorithm>
#include <cstring>

namespace siglab::algorithms {

namespace {
// FNV-1a over a row's bytes: rows are compared byte for byte on a hit, so this only spreads them.
uint64_t hash_row(const float* row, uint32_t dim) {
  uint64_t h = 1469598103934665603ull;
  const auto* p = reinterpret_cast<const uint8_t*>(row);
  for (std::size_t i = 0; i < std::size_t{dim} * sizeof(float); ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}
}  // namespace

void BootstrapRows::gather(const siglab_batch& b) {
  const std::size_t rows = std::size_t{b.n} * b.seq_len, dim = b.obs_dim;
  std::size_t capacity = 16;
  while (capacity < 2 * rows) capacity *= 2;  // load factor <= 1/2
  table_.assign(capacity, -1);
  slot_.assign(rows, -1);
  sources_.clear();
  const std::size_t bytes = dim * sizeof(float);
  for (std::size_t r = 0; r < rows; ++r) {
    if (!b.valid[r]) continue;
    const float* row = b.next_obs + r * dim;
    std::size_t h = hash_row(row, b.obs_dim) & (capacity - 1);
    while (table_[h] >= 0 && std::memcmp(b.next_obs + std::size_t{sources_[table_[h]]} * dim, row, bytes) != 0)
      h = (h + 1) & (capacity - 1);
    if (table_[h] < 0) {
      table_[h] = static_cast<int32_t>(sources_.size());
      sources_.push_back(static_cast<uint32_t>(r));
    }
    slot_[r] = table_[h];
  }
  states_.resize(static_cast<int>(dim), count());
  for (int j = 0; j < count(); ++j)
    std::copy_n(b.next_obs + std::size_t{sources_[j]} * dim, dim, states_.data() + std::size_t(j) * states_.ld());
}

void BootstrapRows::scatter(const float* values, std::vector<float>& out) const {
  out.resize(slot_.size());
  for (std::size_t r = 0; r < slot_.size(); ++r) out[r] = slot_[r] >= 0 ? values[slot_[r]] : 0.0f;
}

}  // namespace siglab::algorithms
