// The next states whose soft value GQE's lambda-return reads, each evaluated once. Of a window
// batch's n x seq_len steps only the valid ones are read (rl::lambda_return_target stops at the
// first invalid step), and windows that overlap on one trajectory hold the same next state in
// several rows. gather() lists every distinct next state of a valid step (distinct by its bytes)
// in the order it first appears; scatter() spreads their values back to the batch's rows, 0 where
// the row is not read.
#pragma once

#include <siglab/nn/matrix.hpp>

#include <siglab/abi/batch.h>

#include <cstdint>
#include <vector>

namespace siglab::algorithms {

class BootstrapRows {
 public:
  // Fills states() with the distinct next states of b's valid steps (obs_dim x count()).
  void gather(const siglab_batch& b);
  int count() const { return static_cast<int>(sources_.size()); }
  nn::ConstMatMap states() const { return states_.cmap(); }
  // values (count() values, in states()' order) onto out (one per batch row, 0 when unread).
  void scatter(const float* values, std::vector<float>& out) const;

 private:
  std::vector<uint32_t> sources_;  // batch row of each distinct state
  std::vector<int32_t> slot_;      // per batch row: index into sources_, or -1 (invalid step)
  std::vector<int32_t> table_;     // open-addressing hash table of indices into sources_
  nn::Tensor states_;
};

}  // namespace siglab::algorithms
