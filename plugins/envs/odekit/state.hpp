// odekit: byte serialisation for env checkpoints (save_state / load_state). Raw little-endian
// host bytes of trivially copyable values: a checkpoint is for the same build on the same
// machine kind, like the golden hashes.
#pragma once

#include <siglab/sdk/types.hpp>

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace odekit {

class StateWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const size_t n = bytes_.size();
    bytes_.resize(n + sizeof(T));
    std::memcpy(bytes_.data() + n, static_cast<const void*>(&value), sizeof(T));
  }
  std::vector<uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<uint8_t> bytes_;
};

class StateReader {
 public:
  // what: names the component in error messages.
  StateReader(std::span<const uint8_t> bytes, const char* what) : bytes_(bytes), what_(what) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    if (bytes_.size() - offset_ < sizeof(T))
      throw siglab::sdk::Error(SIGLAB_E_INVALID_ARGUMENT, std::string(what_) + " state: too short");
    T value;
    std::memcpy(static_cast<void*>(&value), bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  // Throws unless every byte was read.
  void finish() const {
    if (offset_ != bytes_.size())
      throw siglab::sdk::Error(SIGLAB_E_INVALID_ARGUMENT, std::string(what_) + " state: wrong size");
  }

 private:
  std::span<const uint8_t> bytes_;
  const char* what_;
  size_t offset_ = 0;
};

}  // namespace odekit
