#include "cql.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace siglab::algorithms {

namespace {
const std::string kSchema = sdk::extend_schema(Sac::config_schema, R"json({
  "properties": {
    "hidden": {"default": [32, 32], "description": "hidden layer widths of actor and critics (ReLU); the public CQL code's 32/32, 256/256 allowed"},
    "batch_size": {"default": 1024},
    "alpha": {"default": 1, "description": "initial entropy temperature (log alpha starts at 0)"},
    "auto_alpha": {"default": true},
    "critic_grad_clip": {"default": 1},
    "use_demos": {"default": true},
    "pretrain_updates": {"default": 10000, "description": "offline updates on the demonstrations alone before the online loop"},
    "cql_weight": {"type": "number", "default": 1, "minimum": 0, "description": "weight of the conservative term"},
    "cql_samples": {"type": "integer", "default": 10, "minimum": 1, "maximum": 1000, "description": "N: uniform, pi(s) and pi(s') action samples per state"},
    "cql_temperature": {"type": "number", "default": 1, "minimum": 0.000001, "description": "temperature of the logsumexp (> 0)"}
  }
})json");
}  // namespace

const char* const Cql::config_schema = kSchema.c_str();


CqlConfig CqlConfig::from_json(const nlohmann::json& j) {
  const sdk::ConfigReader r(j, "cql", Cql::config_schema);
  CqlConfig c;
  c.sac = SacConfig::read(r);
  r.read("cql_weight", c.weight);
  r.read("cql_samples", c.samples);
  r.read("cql_temperature", c.temperature);
  r.require(c.sac.auto_alpha, "auto_alpha must stay true: CQL tunes alpha");
  r.require(c.weight >= 0, "cql_weight must be >= 0");
  r.require(c.samples >= 1 && c.samples <= 1000, "cql_samples must be in 1..1000");
  r.require(c.temperature > 0, "cql_temperature must be > 0");
  return c;
}

Cql::Cql(const sdk::Context& ctx)
    : Cql(CqlConfig::from_json(ctx.config()), static_cast<int>(ctx.env_spec().obs_dim),
          static_cast<int>(ctx.env_spec().act_dim), ctx.seed(), ctx.host()) {}

Cql::Cql(const CqlConfig& config, int obs_dim, int act_dim, uint64_t seed, const siglab_host* host)
    : Sac(config.sac, obs_dim, act_dim, seed, host), cql_(config) {}

sdk::AlgorithmInfo Cql::info() const {
  sdk::AlgorithmInfo i = Sac::info();
  i.wants_demos = true;
  return i;
}

void Cql::build_input(const siglab_batch& b) {
  const int n = static_cast<int>(b.n), N = static_cast<int>(cql_.samples), block = N * n;
  obs_.resize(obs_dim_, 3 * block + n);
  act_.resize(act_dim_, 3 * block + n);
  offset_.resize(1, 3 * block);
  nn::MatMap obs = obs_.map(), act = act_.map(), offset = offset_.map();
  const nn::ConstMatMap s = nn::batch_view(b.obs, obs_dim_, n), s_next = nn::batch_view(b.next_obs, obs_dim_, n);
  for (int blk = 0; blk < 3; ++blk)
    for (int r = 0; r < N; ++r) obs.middleCols(blk * block + r * n, n) = s;
  obs.middleCols(3 * block, n) = s;
  act.middleCols(3 * block, n) = nn::batch_view(b.act, act_dim_, n);

  // Block 0: uniform actions; log-density -|A| ln 2, so the value adds |A| ln 2.
  for (int c = 0; c < block; ++c)
    for (int d = 0; d < act_dim_; ++d) act(d, c) = static_cast<float>(rng_.uniform(-1.0, 1.0));
  offset.leftCols(block).setConstant(static_cast<float>(act_dim_ * std::log(2.0)));

  // Blocks 1 and 2: policy samples at s (block 1's states themselves) and at s' (tiled), their
  // log-probs detached; both are valued at s.
  tiled_.resize(obs_dim_, block);
  for (int r = 0; r < N; ++r) tiled_.map().middleCols(r * n, n) = s_next;
  const nn::ConstMatMap at_s = nn::map_of(static_cast<const float*>(obs_.data()) + std::size_t(block) * obs_.ld(), obs_dim_, block, obs_.ld());
  // In chunks of columns, like Sac::soft_values (the noise is drawn column by column either way).
  constexpr int kChunk = 1024;
  for (int blk = 1; blk <= 2; ++blk) {
    const nn::ConstMatMap states = blk == 1 ? at_s : tiled_.cmap();
    for (int first = 0; first < block; first += kChunk) {
      const int m = std::min(kChunk, block - first);
      sample_policy(policy_ws_, nn::map_of(states.data() + std::size_t(first) * states.outerStride(), obs_dim_, m,
                                           static_cast<int>(states.outerStride())),
                    policy_head_);
      act.middleCols(blk * block + first, m) = policy_head_.action();
      offset.middleCols(blk * block + first, m) = -policy_head_.log_prob();
    }
  }
}

double Cql::critic_penalty(const siglab_batch& b) {
  if (cql_.weight == 0.0f) return 0.0;
  build_input(b);
  const PenaltyInput in{obs_.cmap(), act_.cmap(), offset_.cmap(), static_cast<int>(b.n), static_cast<int>(cql_.samples)};
  double total = 0.0;
  for (int i = 0; i < 2; ++i) total += conservative_penalty(critic(i), penalty_, in, cql_.weight, cql_.temperature);
  host_.report("loss/cql", total);
  return total;
}

}  // namespace siglab::algorithms
