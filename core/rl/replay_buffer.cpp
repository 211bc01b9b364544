#include <siglab/rl/replay_buffer.hpp>

#include <siglab/rl/mc_returns.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

namespace siglab::rl {

void BatchStorage::resize(uint32_t n, uint32_t seq_len, uint32_t obs_dim, uint32_t act_dim) {
  n_ = n;
  seq_len_ = seq_len;
  obs_dim_ = obs_dim;
  act_dim_ = act_dim;
  const size_t rows = size_t(n) * seq_len;
  obs.resize(rows * obs_dim);
  next_obs.resize(rows * obs_dim);
  act.resize(rows * act_dim);
  reward.resize(rows);
  mask.resize(rows);
  mc_return.resize(rows);
  is_demo.resize(rows);
  is_imagined.resize(rows);
  valid.resize(rows);
}

siglab_batch BatchStorage::view() const {
  siglab_batch b{};
  b.struct_size = sizeof(b);
  b.n = n_;
  b.seq_len = seq_len_;
  b.obs_dim = obs_dim_;
  b.act_dim = act_dim_;
  b.obs = obs.data();
  b.act = act.data();
  b.reward = reward.data();
  b.next_obs = next_obs.data();
  b.mask = mask.data();
  b.mc_return = mc_return.data();
  b.is_demo = is_demo.data();
  b.is_imagined = is_imagined.data();
  b.valid = valid.data();
  return b;
}

ReplayBuffer::ReplayBuffer(uint32_t obs_dim, uint32_t act_dim, size_t capacity)
    : obs_dim_(obs_dim), act_dim_(act_dim), capacity_(capacity) {
  if (capacity == 0) throw std::invalid_argument("replay buffer capacity must be > 0");
  obs_.resize(capacity * obs_dim);
  next_obs_.resize(capacity * obs_dim);
  act_.resize(capacity * act_dim);
  reward_.resize(capacity);
  mask_.resize(capacity);
  mc_return_.resize(capacity, std::numeric_limits<float>::quiet_NaN());
  is_demo_.resize(capacity);
  is_imagined_.resize(capacity);
  episode_.resize(capacity, 0);
}

void ReplayBuffer::add(const float* obs, const float* act, float reward, const float* next_obs, float mask,
                       bool demo, bool imagined) {
  if (protected_ == capacity_) throw std::runtime_error("replay buffer: every slot holds protected demonstrations");
  const size_t s = head_;
  std::memcpy(&obs_[s * obs_dim_], obs, obs_dim_ * sizeof(float));
  std::memcpy(&next_obs_[s * obs_dim_], next_obs, obs_dim_ * sizeof(float));
  std::memcpy(&act_[s * act_dim_], act, act_dim_ * sizeof(float));
  reward_[s] = reward;
  mask_[s] = mask;
  mc_return_[s] = std::numeric_limits<float>::quiet_NaN();
  is_demo_[s] = demo;
  is_imagined_[s] = imagined;
  episode_[s] = episode_counter_;
  open_episode_.push_back(s);
  if (demo) demo_slots_.push_back(s);
  head_ = next_slot(s);
  size_ = std::min(size_ + 1, capacity_);
}

void ReplayBuffer::end_episode(bool terminal, double mc_gamma) {
  if (mc_gamma >= 0.0 && !open_episode_.empty()) {
    // Slots overwritten while the episode was still open hold another episode now: skip them.
    std::vector<float> r, m, g(open_episode_.size());
    r.reserve(open_episode_.size());
    m.reserve(open_episode_.size());
    for (size_t s : open_episode_) {
      r.push_back(reward_[s]);
      m.push_back(mask_[s]);
    }
    mc_returns(r.data(), m.data(), r.size(), terminal, mc_gamma, g.data());
    for (size_t i = 0; i < open_episode_.size(); ++i)
      if (episode_[open_episode_[i]] == episode_counter_) mc_return_[open_episode_[i]] = g[i];
  }
  open_episode_.clear();
  ++episode_counter_;
}

void ReplayBuffer::protect_stored() {
  if (size_ == capacity_ && protected_ == 0 && head_ != 0)
    throw std::logic_error("replay buffer: protect_stored after the ring wrapped");
  protected_ = size_;
  head_ = protected_ == capacity_ ? protected_ : size_;
}

void ReplayBuffer::copy_slot(size_t from, ReplayBuffer& to, size_t slot) const {
  std::memcpy(&to.obs_[slot * obs_dim_], &obs_[from * obs_dim_], obs_dim_ * sizeof(float));
  std::memcpy(&to.next_obs_[slot * obs_dim_], &next_obs_[from * obs_dim_], obs_dim_ * sizeof(float));
  std::memcpy(&to.act_[slot * act_dim_], &act_[from * act_dim_], act_dim_ * sizeof(float));
  to.reward_[slot] = reward_[from];
  to.mask_[slot] = mask_[from];
  to.mc_return_[slot] = mc_return_[from];
  to.is_demo_[slot] = is_demo_[from];
  to.is_imagined_[slot] = is_imagined_[from];
  to.episode_[slot] = episode_[from];
}

void ReplayBuffer::set_capacity(size_t capacity) {
  if (capacity == 0) throw std::invalid_argument("replay buffer capacity must be > 0");
  if (capacity < protected_)
    throw std::invalid_argument("replay buffer: capacity " + std::to_string(capacity) + " is below the " +
                                std::to_string(protected_) + " protected demonstrations it holds");
  if (capacity == capacity_) return;
  // The kept steps laid out oldest first: the prefix in place, then the newest of the ring.
  ReplayBuffer next(obs_dim_, act_dim_, capacity);
  const size_t keep_ring = std::min(size_ - protected_, capacity - protected_);
  const size_t first_age = size_ - keep_ring;  // the oldest ring step kept
  constexpr size_t kGone = std::numeric_limits<size_t>::max();
  std::vector<size_t> new_slot(capacity_, kGone);
  for (size_t age = 0; age < size_; ++age) {
    if (age >= protected_ && age < first_age) continue;
    const size_t to = age < protected_ ? age : protected_ + (age - first_age);
    copy_slot(slot_of_age(age), next, to);
    new_slot[slot_of_age(age)] = to;
  }
  next.protected_ = protected_;
  next.size_ = protected_ + keep_ring;
  next.head_ = next.size_ < capacity ? next.size_ : protected_;  // full: the oldest ring slot is next
  next.episode_counter_ = episode_counter_;
  // Slots of the open episode that are gone (or already held another episode) drop out of it.
  for (size_t s : open_episode_)
    if (new_slot[s] != kGone && episode_[s] == episode_counter_) next.open_episode_.push_back(new_slot[s]);
  for (size_t s : demo_slots_)
    if (new_slot[s] != kGone && is_demo_[s]) next.demo_slots_.push_back(new_slot[s]);
  *this = std::move(next);
}

size_t ReplayBuffer::bytes_allocated() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(obs_) + bytes(act_) + bytes(reward_) + bytes(next_obs_) + bytes(mask_) + bytes(mc_return_) +
         bytes(is_demo_) + bytes(is_imagined_) + bytes(episode_);
}

namespace {

// The first n rows (of `width` values each) of a per-slot array.
template <class T>
void put_rows(nn::ByteWriter& w, const std::vector<T>& v, size_t n, size_t width) {
  w.put_array(std::span<const T>(v.data(), n * width));
}
template <class T>
void get_rows(nn::ByteReader& r, std::vector<T>& v, size_t n, size_t width) {
  r.get_array(std::span<T>(v.data(), n * width));
}

}  // namespace

void ReplayBuffer::save(nn::ByteWriter& w) const {
  w.put<uint32_t>(obs_dim_);
  w.put<uint32_t>(act_dim_);
  w.put<uint64_t>(capacity_);
  w.put<uint64_t>(protected_);
  w.put<uint64_t>(head_);
  w.put<uint64_t>(size_);
  w.put<uint32_t>(episode_counter_);
  put_rows(w, obs_, size_, obs_dim_);
  put_rows(w, act_, size_, act_dim_);
  put_rows(w, reward_, size_, 1);
  put_rows(w, next_obs_, size_, obs_dim_);
  put_rows(w, mask_, size_, 1);
  put_rows(w, mc_return_, size_, 1);
  put_rows(w, is_demo_, size_, 1);
  put_rows(w, is_imagined_, size_, 1);
  put_rows(w, episode_, size_, 1);
  w.put_array(std::span<const size_t>(open_episode_));
  w.put_array(std::span<const size_t>(demo_slots_));
}

void ReplayBuffer::load(nn::ByteReader& r) {
  if (r.get<uint32_t>() != obs_dim_ || r.get<uint32_t>() != act_dim_ || r.get<uint64_t>() != capacity_)
    throw std::runtime_error("replay buffer state of other dimensions or capacity");
  ReplayBuffer next(obs_dim_, act_dim_, capacity_);
  next.protected_ = r.get<uint64_t>();
  next.head_ = r.get<uint64_t>();
  next.size_ = r.get<uint64_t>();
  next.episode_counter_ = r.get<uint32_t>();
  if (next.size_ > capacity_ || next.protected_ > next.size_ || next.head_ > capacity_)
    throw std::runtime_error("replay buffer state: inconsistent size, head or protected prefix");
  get_rows(r, next.obs_, next.size_, obs_dim_);
  get_rows(r, next.act_, next.size_, act_dim_);
  get_rows(r, next.reward_, next.size_, 1);
  get_rows(r, next.next_obs_, next.size_, obs_dim_);
  get_rows(r, next.mask_, next.size_, 1);
  get_rows(r, next.mc_return_, next.size_, 1);
  get_rows(r, next.is_demo_, next.size_, 1);
  get_rows(r, next.is_imagined_, next.size_, 1);
  get_rows(r, next.episode_, next.size_, 1);
  auto get_slots = [&](std::vector<size_t>& out) {
    const uint64_t n = r.get<uint64_t>();
    if (n > capacity_) throw std::runtime_error("replay buffer state: more slots listed than it holds");
    out.resize(n);
    // Read one by one (put_array's layout: the count, then the values), each slot checked.
    for (auto& slot : out) {
      slot = r.get<size_t>();
      if (slot >= capacity_) throw std::runtime_error("replay buffer state: slot out of range");
    }
  };
  get_slots(next.open_episode_);
  get_slots(next.demo_slots_);
  *this = std::move(next);
}

size_t ReplayBuffer::next_slot(size_t slot) const { return slot + 1 < capacity_ ? slot + 1 : protected_; }

size_t ReplayBuffer::slot_of_age(size_t age) const {
  if (age < protected_) return age;
  const size_t ring = capacity_ - protected_;
  const size_t ring_size = size_ - protected_;
  // Oldest ring slot: head_ once the ring is full, else the ring's start.
  const size_t oldest = ring_size == ring ? head_ : protected_;
  return protected_ + (oldest - protected_ + (age - protected_)) % ring;
}

void ReplayBuffer::copy_row(size_t slot, BatchStorage& out, uint32_t row, bool valid) const {
  float* o = &out.obs[size_t(row) * obs_dim_];
  float* no = &out.next_obs[size_t(row) * obs_dim_];
  float* a = &out.act[size_t(row) * act_dim_];
  if (!valid) {
    std::fill(o, o + obs_dim_, 0.0f);
    std::fill(no, no + obs_dim_, 0.0f);
    std::fill(a, a + act_dim_, 0.0f);
    out.reward[row] = 0.0f;
    out.mask[row] = 0.0f;
    out.mc_return[row] = std::numeric_limits<float>::quiet_NaN();
    out.is_demo[row] = out.is_imagined[row] = out.valid[row] = 0;
    return;
  }
  std::memcpy(o, &obs_[slot * obs_dim_], obs_dim_ * sizeof(float));
  std::memcpy(no, &next_obs_[slot * obs_dim_], obs_dim_ * sizeof(float));
  std::memcpy(a, &act_[slot * act_dim_], act_dim_ * sizeof(float));
  out.reward[row] = reward_[slot];
  out.mask[row] = mask_[slot];
  out.mc_return[row] = mc_return_[slot];
  out.is_demo[row] = is_demo_[slot];
  out.is_imagined[row] = is_imagined_[slot];
  out.valid[row] = 1;
}

void ReplayBuffer::sample_into(sdk::Rng& rng, uint32_t n, uint32_t seq_len, BatchStorage& out, uint32_t first) const {
  if (size_ == 0) throw std::logic_error("replay buffer: sample from an empty buffer");
  for (uint32_t i = 0; i < n; ++i) {
    size_t slot = slot_of_age(rng.below(size_));
    const uint32_t episode = episode_[slot];
    const uint32_t base = (first + i) * seq_len;
    bool alive = true;
    for (uint32_t j = 0; j < seq_len; ++j) {
      // A window ends at a terminal, at another episode, or at the newest stored step.
      if (j > 0) {
        alive = alive && mask_[slot] != 0.0f && next_slot(slot) != head_;
        slot = next_slot(slot);
        alive = alive && episode_[slot] == episode;
      }
      copy_row(slot, out, base + j, alive);
    }
  }
}

uint32_t ReplayBuffer::sample_distinct_into(sdk::Rng& rng, uint32_t n, BatchStorage& out, uint32_t first) const {
  if (size_ == 0) throw std::logic_error("replay buffer: sample from an empty buffer");
  const size_t m = std::min<size_t>(n, size_);
  // Floyd: for j in [size - m, size), take a uniform age in [0, j], or j itself if already taken.
  std::vector<size_t> ages;
  ages.reserve(m);
  for (size_t j = size_ - m; j < size_; ++j) {
    const size_t age = rng.below(j + 1);
    ages.push_back(std::find(ages.begin(), ages.end(), age) == ages.end() ? age : j);
  }
  for (size_t i = 0; i < m; ++i) copy_row(slot_of_age(ages[i]), out, first + uint32_t(i), true);
  return uint32_t(m);
}

void ReplayBuffer::read_into(size_t first, uint32_t n, BatchStorage& out, uint32_t row) const {
  if (first > size_ || n > size_ - first)
    throw std::out_of_range("replay buffer: read of " + std::to_string(n) + " transitions from " + std::to_string(first) +
                            " past the " + std::to_string(size_) + " stored");
  for (uint32_t i = 0; i < n; ++i) copy_row(slot_of_age(first + i), out, row + i, true);
}

void ReplayBuffer::sample_demos_into(sdk::Rng& rng, uint32_t n, BatchStorage& out, uint32_t first) const {
  if (demo_slots_.empty()) throw std::logic_error("replay buffer: no demonstrations to sample");
  for (uint32_t i = 0; i < n; ++i) copy_row(demo_slots_[rng.below(demo_slots_.size())], out, first + i, true);
}

}  // namespace siglab::rl
