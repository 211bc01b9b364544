// OEFD (Nair et al. 2018): TD3 plus demonstrations and a behaviour-cloning term on the actor with
// the Q-filter (Nair et al. 2018; docs/architecture.md). Every update the host hands it demo_batch_size
// demonstration transitions (info().demo_batch_size); every actor update adds
//   lambda_BC * L_BC,   lambda_BC = bc_weight * bc_decay^(critic updates so far)
// to TD3's -mean Q1(s, pi(s)) (q_filter.hpp). Critics, targets and MCAC are TD3's.
#pragma once

#include "q_filter.hpp"
#include "td3.hpp"

namespace siglab::algorithms {

struct OefdConfig {
  Td3Config td3;  // with use_demos on
  uint32_t demo_batch_size{};
  float bc_weight{};  // lambda_BC
  float bc_decay{};   // multiplies lambda_BC once per update (1: constant)

  // Values: the schema (config_schema), the one place a default is written.
  static OefdConfig from_json(const nlohmann::json& j);
  static OefdConfig defaults() { return from_json(nlohmann::json::object()); }
};

class Oefd final : public Td3 {
 public:
  static constexpr const char* name = "oefd";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description =
      "OEFD: TD3 with demonstrations and a Q-filtered behaviour-cloning loss on the actor; "
      "mcac=true adds the Monte Carlo lower bound";
  static const char* const config_schema;

  explicit Oefd(const sdk::Context& ctx);
  Oefd(const OefdConfig& config, int obs_dim, int act_dim, uint64_t seed, const siglab_host* host = nullptr);

  sdk::AlgorithmInfo info() const override;
  double actor_penalty(const siglab_batch* demos) override;

  // lambda_BC now.
  float bc_weight() const;
  // The last actor update's L_BC and filter ((1 x demo_batch_size), for tests).
  const BcLoss& last_bc() const { return last_bc_; }
  nn::ConstMatMap last_filter() const { return filter_.cmap(); }

 protected:
  const char* name_of() const override { return name; }

 private:
  OefdConfig oefd_;
  BcLoss last_bc_{0.0, 0};
  nn::MlpWorkspace demo_ws_;
  nn::QWorkspace q_demo_ws_, q_policy_ws_;
  nn::Tensor filter_, d_pi_;
};

}  // namespace siglab::algorithms
