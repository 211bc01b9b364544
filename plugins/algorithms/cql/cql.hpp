// CQL(H) on SAC (Kumar et al. 2020): SAC with automatic alpha, plus for each
// critic the conservative term of conservative_penalty.hpp (N action samples per state), its
// gradients added to the critic's MSE before a gradient-norm clip. Defaults are the public code's:
// hidden 32/32, batch 1024, clip 1, 10,000 pretraining updates on the demonstrations, then online.
// Acting is SAC's: samples in training (the public code's deterministic acting is a bug).
#pragma once

#include "conservative_penalty.hpp"
#include "sac.hpp"

namespace siglab::algorithms {

struct CqlConfig {
  SacConfig sac;             // with CQL's defaults (its schema patches SAC's)
  float weight{};       // weight of the conservative term
  uint32_t samples{};     // N action samples per state and kind
  float temperature{};  // of the logsumexp

  // Values: the schema (config_schema), the one place a default is written.
  static CqlConfig from_json(const nlohmann::json& j);
  static CqlConfig defaults() { return from_json(nlohmann::json::object()); }
};

class Cql final : public Sac {
 public:
  static constexpr const char* name = "cql";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description =
      "CQL(H) on SAC: automatic alpha, a conservative logsumexp term per critic, gradient clipping, "
      "offline pretraining on the demonstrations then online; mcac=true adds the Monte Carlo lower bound";
  static const char* const config_schema;

  explicit Cql(const sdk::Context& ctx);
  Cql(const CqlConfig& config, int obs_dim, int act_dim, uint64_t seed, const siglab_host* host = nullptr);

  sdk::AlgorithmInfo info() const override;
  double critic_penalty(const siglab_batch& batch) override;

  const CqlConfig& cql_config() const { return cql_; }

 protected:
  const char* name_of() const override { return name; }

 private:
  // Fills obs_/act_/offset_: the penalty's input for this batch (shared by both critics).
  void build_input(const siglab_batch& b);

  CqlConfig cql_;
  nn::MlpWorkspace policy_ws_;
  nn::TanhGaussian policy_head_;
  PenaltyScratch penalty_;
  nn::Tensor tiled_, obs_, act_, offset_;
};

}  // namespace siglab::algorithms
