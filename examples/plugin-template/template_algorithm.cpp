// A siglab algorithm plugin, start to finish. Copy this folder to begin a new algorithm.
//
// Steps:
//   1. Derive one class from siglab::sdk::Algorithm (or sdk::Env, sdk::Generator).
//   2. Give it the four static strings: name (unique, [a-z0-9_-]), version, description, and the
//      JSON Schema of its config. The host validates the user's config against it; read it with
//      sdk::ConfigReader, which takes a missing key's value from the schema's "default", so each
//      default is written once, in the schema. Write the schema in a raw string with a named
//      delimiter, R"schema( ... )schema": with a bare R"( ... )" a `)"` inside a description
//      ends the string early, and the compiler then reports an abstract class instead.
//   3. Write the constructor (const siglab::sdk::Context&): config, seed, the task's spec.
//   4. Override info() (what the trainer should feed it), act() and update().
//   5. Report losses with siglab::sdk::Host::report; they land in the database's scalars table.
//   6. Throw siglab::sdk::Error (or any exception) on failure: the SDK turns it into a status and
//      a message at the C boundary; nothing C++ crosses it.
//   7. End the file with one SIGLAB_PLUGIN line naming the library and its classes.
//
// This one is deliberately simple: it acts with Gaussian noise around a running mean of the
// actions it was trained on (so it does not learn a task) and reports the batch reward mean.
#include <siglab/sdk/config.hpp>
#include <siglab/sdk/plugin.hpp>
#include <siglab/sdk/random.hpp>

#include <algorithm>
#include <vector>

namespace {

class TemplateAlgorithm final : public siglab::sdk::Algorithm {
 public:
  static constexpr const char* name = "template";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description = "out-of-tree template: Gaussian actions around the mean replayed action";
  static constexpr const char* config_schema = R"schema({
    "type": "object", "additionalProperties": false,
    "properties": {
      "noise": {"type": "number", "default": 0.3, "minimum": 0, "description": "action noise std"},
      "batch_size": {"type": "integer", "default": 64, "minimum": 1, "maximum": 65536}
    }})schema";

  explicit TemplateAlgorithm(const siglab::sdk::Context& ctx)
      : act_dim_(ctx.env_spec().act_dim), mean_(act_dim_, 0.0f), rng_(ctx.seed()), host_(ctx.host()) {
    const siglab::sdk::ConfigReader config(ctx.config(), name, config_schema);  // unknown keys refused
    noise_ = config.get<double>("noise");
    batch_size_ = config.get<uint32_t>("batch_size");
  }

  siglab::sdk::AlgorithmInfo info() const override {
    siglab::sdk::AlgorithmInfo i;
    i.batch_size = batch_size_;
    return i;
  }

  void act(const float*, uint32_t n, bool deterministic, float* act) override {
    for (uint32_t i = 0; i < n; ++i)
      for (uint32_t j = 0; j < act_dim_; ++j) {
        const double a = mean_[j] + (deterministic ? 0.0 : noise_ * rng_.normal());
        act[i * act_dim_ + j] = static_cast<float>(std::clamp(a, -1.0, 1.0));
      }
  }

  void update(const siglab_batch& batch, const siglab_batch*, int64_t) override {
    double reward = 0.0;
    for (uint32_t i = 0; i < batch.n; ++i) {
      reward += batch.reward[i];
      for (uint32_t j = 0; j < act_dim_; ++j) mean_[j] = 0.999f * mean_[j] + 0.001f * batch.act[i * act_dim_ + j];
    }
    host_.report("template/batch_reward", reward / batch.n);
  }

 private:
  uint32_t act_dim_;
  std::vector<float> mean_;
  double noise_ = 0.0;
  uint32_t batch_size_ = 0;
  siglab::sdk::Rng rng_;
  siglab::sdk::Host host_;
};

}  // namespace

SIGLAB_PLUGIN("template-plugin", "1.0.0", TemplateAlgorithm)
