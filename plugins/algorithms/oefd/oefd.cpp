#include "oefd.hpp"

#include <cmath>
#include <string>

namespace siglab::algorithms {

namespace {
const std::string kSchema = sdk::extend_schema(Td3::config_schema, R"json({
  "properties": {
    "use_demos": {"default": true, "description": "seed the replay buffer with demonstrations (OEFD's behaviour cloning samples them)"},
    "demo_batch_size": {"type": "integer", "default": 128, "minimum": 1, "maximum": 65536, "description": "demonstration transitions per update for the behaviour-cloning loss"},
    "bc_weight": {"type": "number", "default": 1, "minimum": 0, "description": "lambda_BC, the weight of the Q-filtered behaviour-cloning loss"},
    "bc_decay": {"type": "number", "default": 1, "minimum": 0, "maximum": 1, "description": "lambda_BC is multiplied by this once per update (1: constant)"}
  }
})json");
}  // namespace

const char* const Oefd::config_schema = kSchema.c_str();

OefdConfig OefdConfig::from_json(const nlohmann::json& j) {
  const sdk::ConfigReader r(j, "oefd", Oefd::config_schema);
  OefdConfig c;
  c.td3 = Td3Config::read(r);
  r.read("demo_batch_size", c.demo_batch_size);
  r.read("bc_weight", c.bc_weight);
  r.read("bc_decay", c.bc_decay);
  r.require(c.td3.use_demos, "use_demos must stay true: the behaviour-cloning loss samples demonstrations");
  r.require(c.demo_batch_size >= 1, "demo_batch_size must be >= 1");
  r.require(c.bc_weight >= 0, "bc_weight must be >= 0");
  r.require(c.bc_decay >= 0 && c.bc_decay <= 1, "bc_decay must be in [0, 1]");
  return c;
}

Oefd::Oefd(const sdk::Context& ctx)
    : Oefd(OefdConfig::from_json(ctx.config()), static_cast<int>(ctx.env_spec().obs_dim),
           static_cast<int>(ctx.env_spec().act_dim), ctx.seed(), ctx.host()) {}

Oefd::Oefd(const OefdConfig& config, int obs_dim, int act_dim, uint64_t seed, const siglab_host* host)
    : Td3(config.td3, obs_dim, act_dim, seed, host), oefd_(config) {}

sdk::AlgorithmInfo Oefd::info() const {
  sdk::AlgorithmInfo i = Td3::info();
  i.wants_demos = true;
  i.demo_batch_size = oefd_.demo_batch_size;
  return i;
}

float Oefd::bc_weight() const {
  return oefd_.bc_decay == 1.0f ? oefd_.bc_weight
                                : static_cast<float>(oefd_.bc_weight * std::pow(double(oefd_.bc_decay), double(updates_)));
}

double Oefd::actor_penalty(const siglab_batch* demos) {
  if (demos == nullptr || demos->n == 0) return 0.0;
  if (static_cast<int>(demos->obs_dim) != obs_dim_ || static_cast<int>(demos->act_dim) != act_dim_ || demos->seq_len != 1)
    throw sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "oefd update: demo batch with the wrong dims");
  const int m = static_cast<int>(demos->n);
  const nn::ConstMatMap obs = nn::batch_view(demos->obs, obs_dim_, m);
  const nn::ConstMatMap demo_action = nn::batch_view(demos->act, act_dim_, m);
  const nn::ConstMatMap pi = actor_.forward(demo_ws_, obs);
  // The filter compares Q1 of the demo action and of the policy's; no gradient passes through it.
  const nn::ConstMatMap q_demo = critic(0).forward(q_demo_ws_, obs, demo_action);
  const nn::ConstMatMap q_policy = critic(0).forward(q_policy_ws_, obs, pi);
  filter_.resize(1, m);
  q_filter(q_demo, q_policy, filter_.map());
  const float weight = bc_weight();
  d_pi_.resize(act_dim_, m);
  last_bc_ = filtered_bc_loss(pi, demo_action, filter_.cmap(), weight, d_pi_.map());
  actor_.backward(demo_ws_, d_pi_.cmap(), nn::GradMode::accumulate, nullptr);
  host_.report("loss/bc", last_bc_.loss);
  host_.report("bc/kept_fraction", double(last_bc_.kept) / m);
  return weight * last_bc_.loss;
}

}  // namespace siglab::algorithms
