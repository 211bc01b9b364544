// The host's replay buffer: struct-of-arrays float storage, a FIFO ring after a protected prefix
// (demonstrations are never evicted), Monte Carlo returns filled in when an episode ends, and
// sampling of single transitions or of windows of consecutive steps of one trajectory.
#pragma once

#include <siglab/base/bytes.hpp>

#include <siglab/abi/batch.h>
#include <siglab/base/random.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace siglab::rl {

// Host-owned arrays behind a siglab_batch; resized once, reused for every batch.
class BatchStorage {
 public:
  void resize(uint32_t n, uint32_t seq_len, uint32_t obs_dim, uint32_t act_dim);
  siglab_batch view() const;
  uint32_t rows() const { return n_ * seq_len_; }

  std::vector<float> obs, act, reward, next_obs, mask, mc_return;
  std::vector<uint8_t> is_demo, is_imagined, valid;

 private:
  uint32_t n_ = 0, seq_len_ = 1, obs_dim_ = 0, act_dim_ = 0;
};

class ReplayBuffer {
 public:
  ReplayBuffer(uint32_t obs_dim, uint32_t act_dim, size_t capacity);
  // What the constructor allocates for this capacity, so a host can refuse a size before trying.
  static double bytes_for(uint32_t obs_dim, uint32_t act_dim, double capacity) {
    return capacity * (sizeof(float) * (2.0 * obs_dim + act_dim + 3) + 2 * sizeof(uint8_t) + sizeof(uint32_t));
  }

  // Appends one step of the episode in progress (time order). act is normalised to [-1,1].
  void add(const float* obs, const float* act, float reward, const float* next_obs, float mask, bool demo,
           bool imagined);
  // Closes the episode in progress. With mc_gamma >= 0 its Monte Carlo returns are filled in
  // (terminal: whether its last step was a true end); otherwise they stay NaN (imagined data).
  void end_episode(bool terminal, double mc_gamma);
  // Everything stored so far stays for good; the ring continues after it. Call once, before any
  // eviction (the trainer does it right after collecting demonstrations).
  void protect_stored();
  // A new capacity that keeps the newest transitions: the protected prefix stays whole, the ring
  // keeps its most recent min(ring size, capacity - protected) steps in their order, with their
  // episodes (windows still end where they did) and the episode in progress. The buffer then
  // fills on from where it stands. Throws std::invalid_argument for a capacity below the protected
  // prefix (demonstrations are never evicted) or 0; keeps its contents when anything throws.
  void set_capacity(size_t capacity);

  size_t size() const { return size_; }
  size_t capacity() const { return capacity_; }
  size_t demo_count() const { return demo_slots_.size(); }
  uint32_t obs_dim() const { return obs_dim_; }
  uint32_t act_dim() const { return act_dim_; }
  // Bytes held by the per-slot arrays (what a 1M buffer really costs).
  size_t bytes_allocated() const;

  // Checkpoints: every slot stored so far (slots fill from 0, so [0, size()) is what is held),
  // the ring position, the protected prefix and the episode in progress. load requires a buffer
  // of the same dims and capacity and replaces this one's contents whole, or throws and keeps them.
  void save(nn::ByteWriter& w) const;
  void load(nn::ByteReader& r);

  // Fills rows [first, first + n) of out (already resized) with n uniform samples of seq_len steps.
  // Requires size() > 0.
  void sample_into(sdk::Rng& rng, uint32_t n, uint32_t seq_len, BatchStorage& out, uint32_t first) const;
  // min(n, size()) different transitions (seq_len 1) into rows [first, ...) of out, uniformly
  // without replacement (Floyd's algorithm); returns how many. Requires size() > 0.
  uint32_t sample_distinct_into(sdk::Rng& rng, uint32_t n, BatchStorage& out, uint32_t first) const;
  // Rows [row, row + n) of out (already resized, seq_len 1) get the stored transitions of ages
  // [first, first + n) in insertion order (age 0: the oldest still stored, demonstrations first).
  // Throws std::out_of_range when first + n > size().
  void read_into(size_t first, uint32_t n, BatchStorage& out, uint32_t row) const;
  // Uniform samples among demonstration transitions only (seq_len 1). Requires demo_count() > 0.
  void sample_demos_into(sdk::Rng& rng, uint32_t n, BatchStorage& out, uint32_t first) const;

 private:
  size_t slot_of_age(size_t age) const;  // 0 = oldest stored
  size_t next_slot(size_t slot) const;
  void copy_row(size_t slot, BatchStorage& out, uint32_t row, bool valid) const;
  void copy_slot(size_t from, ReplayBuffer& to, size_t slot) const;  // every per-slot array

  uint32_t obs_dim_, act_dim_;
  size_t capacity_;
  size_t protected_ = 0;  // slots [0, protected_) are permanent
  size_t head_ = 0;       // next slot to write
  size_t size_ = 0;
  uint32_t episode_counter_ = 1;
  std::vector<float> obs_, act_, reward_, next_obs_, mask_, mc_return_;
  std::vector<uint8_t> is_demo_, is_imagined_;
  std::vector<uint32_t> episode_;       // which episode each slot holds (0 = empty)
  std::vector<size_t> open_episode_;    // slots of the episode in progress
  std::vector<size_t> demo_slots_;
};

}  // namespace siglab::rl
