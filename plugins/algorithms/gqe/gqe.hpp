// GQE: SAC with a lambda-return critic target (docs/architecture.md, "The algorithms, and what they share"). The host hands it windows
// of n consecutive steps of one stored trajectory (info().seq_len = n; real and imagined alike),
// every valid step's soft value V(s'_k) = min_i Qbar_i(s'_k, a') - alpha log pi(a'|s'_k),
// a' ~ pi(s'_k), is bootstrapped (once per distinct next state: overlapping windows share it),
// and the target is rl::lambda_return_target over the window (MCAC: its first step's Monte Carlo
// return bounds it). Critics and actor train on the window's first step, as SAC.
#pragma once

#include "bootstrap_rows.hpp"
#include "sac.hpp"

namespace siglab::algorithms {

struct GqeConfig {
  SacConfig sac;
  uint32_t n{};      // window length (steps per target)
  float lambda{};  // lambda of the lambda-return

  // Values: the schema (config_schema), the one place a default is written.
  static GqeConfig from_json(const nlohmann::json& j);
  static GqeConfig defaults() { return from_json(nlohmann::json::object()); }
};

class Gqe final : public Sac {
 public:
  static constexpr const char* name = "gqe";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description =
      "GQE: SAC with a normalised truncated lambda-return target over n consecutive steps of one "
      "trajectory; mcac=true adds the Monte Carlo lower bound";
  static const char* const config_schema;

  explicit Gqe(const sdk::Context& ctx);
  Gqe(const GqeConfig& config, int obs_dim, int act_dim, uint64_t seed, const siglab_host* host = nullptr);

  sdk::AlgorithmInfo info() const override;
  void compute_target(const siglab_batch& batch) override;

  const GqeConfig& gqe_config() const { return gqe_; }
  // Next states the last compute_target evaluated (the distinct ones of valid steps).
  int evaluated_states() const { return bootstrap_.count(); }

 protected:
  const char* name_of() const override { return name; }

 private:
  GqeConfig gqe_;
  BootstrapRows bootstrap_;
  std::vector<float> row_values_;  // the bootstrap value of every batch row
};

}  // namespace siglab::algorithms
