// Uniform random actions: the baseline every learning curve should beat, and the algorithm that
// exercises the trainer before any learning algorithm is trusted.
#include <siglab/sdk/plugin.hpp>
#include <siglab/sdk/random.hpp>

namespace {

class RandomAlgorithm final : public siglab::sdk::Algorithm {
 public:
  static constexpr const char* name = "random";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description = "uniform random actions in [-1,1]; learns nothing";
  static constexpr const char* config_schema = R"({"type": "object", "additionalProperties": false, "properties": {}})";

  explicit RandomAlgorithm(const siglab::sdk::Context& ctx)
      : act_dim_(ctx.env_spec().act_dim), rng_(ctx.seed()) {}

  siglab::sdk::AlgorithmInfo info() const override {
    siglab::sdk::AlgorithmInfo i;
    i.batch_size = 0;  // never asks for a batch: update is not called
    return i;
  }
  void act(const float*, uint32_t n, bool /*deterministic*/, float* act) override {
    for (uint32_t i = 0; i < n * act_dim_; ++i) act[i] = static_cast<float>(rng_.uniform(-1.0, 1.0));
  }
  void update(const siglab_batch&, const siglab_batch*, int64_t) override {}

  std::vector<uint8_t> save_state() const override {
    std::vector<uint8_t> bytes(sizeof rng_);
    std::memcpy(bytes.data(), &rng_, sizeof rng_);
    return bytes;
  }
  void load_state(std::span<const uint8_t> bytes) override {
    if (bytes.size() != sizeof rng_) throw siglab::sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "random state: wrong size");
    std::memcpy(&rng_, bytes.data(), sizeof rng_);
  }

 private:
  uint32_t act_dim_;
  siglab::sdk::Rng rng_;
};

}  // namespace

SIGLAB_PLUGIN("siglab-random", "1.0.0", RandomAlgorithm)
