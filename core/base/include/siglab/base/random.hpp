// siglab base: a small, fast, platform-independent RNG (xoshiro256++ seeded by splitmix64), the
// SDK's sdk::Rng (also reached as <siglab/sdk/random.hpp>). Its own header-only target so that
// siglab::nn and siglab::rl draw from it without depending on the SDK.
// std::uniform_real_distribution and std::normal_distribution differ between standard libraries,
// so golden-hash determinism tests would not travel; these formulas are fixed here.
#pragma once

#include <cmath>
#include <cstdint>

namespace siglab::sdk {

class Rng {
 public:
  explicit Rng(uint64_t seed = 0) { reseed(seed); }

  void reseed(uint64_t seed) {
    uint64_t x = seed;
    for (auto& s : s_) s = splitmix64(x);
    has_spare_ = 0;
  }

  uint64_t next_u64() {
    const uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; bias below 2^-64 * n).
  uint64_t below(uint64_t n) {
    return static_cast<uint64_t>((static_cast<unsigned __int128>(next_u64()) * n) >> 64);
  }
  // Standard normal (Marsaglia polar method; keeps the spare draw).
  double normal() {
    if (has_spare_) {
      has_spare_ = 0;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double m = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * m;
    has_spare_ = 1;
    return u * m;
  }
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

  // A seed for a child stream (a new episode, a second instance) that does not overlap this one.
  uint64_t derive(uint64_t salt) {
    uint64_t x = next_u64() ^ (salt * 0x9E3779B97F4A7C15ull);
    return splitmix64(x);
  }

  static uint64_t splitmix64(uint64_t& x) {
    uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
  double spare_ = 0.0;
  // A full word, not a bool: the object then has no padding bytes, so copying it as bytes into a
  // checkpoint gives equal bytes for equal states (the low byte is the flag, as a bool's was).
  uint64_t has_spare_ = 0;
};

static_assert(sizeof(Rng) == 6 * sizeof(uint64_t), "sdk::Rng must stay free of padding bytes");

}  // namespace siglab::sdk
