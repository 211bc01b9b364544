#include "gqe.hpp"

#include <siglab/rl/targets.hpp>

#include <string>

namespace siglab::algorithms {

namespace {
const std::string kSchema = sdk::extend_schema(Sac::config_schema, R"json({
  "properties": {
    "n": {"type": "integer", "default": 16, "minimum": 1, "maximum": 1024, "description": "window length: the lambda-return spans n consecutive steps of one trajectory (Navigation 32, Extraction 8, Push 16, Door 16, Lift 16)"},
    "lambda": {"type": "number", "default": 0.9, "minimum": 0, "maximum": 1, "description": "lambda of the lambda-return (Navigation 0.9, Extraction 0.95, Push 0.95, Door 0.9, Lift 0.9)"}
  }
})json");
}  // namespace

const char* const Gqe::config_schema = kSchema.c_str();

GqeConfig GqeConfig::from_json(const nlohmann::json& j) {
  const sdk::ConfigReader r(j, "gqe", Gqe::config_schema);
  GqeConfig c;
  c.sac = SacConfig::read(r);
  r.read("n", c.n);
  r.read("lambda", c.lambda);
  r.require(c.n >= 1 && c.n <= 1024, "n must be in 1..1024");
  r.require(c.lambda >= 0 && c.lambda <= 1, "lambda must be in [0, 1]");
  return c;
}

Gqe::Gqe(const sdk::Context& ctx)
    : Gqe(GqeConfig::from_json(ctx.config()), static_cast<int>(ctx.env_spec().obs_dim),
          static_cast<int>(ctx.env_spec().act_dim), ctx.seed(), ctx.host()) {}

Gqe::Gqe(const GqeConfig& config, int obs_dim, int act_dim, uint64_t seed, const siglab_host* host)
    : Sac(config.sac, obs_dim, act_dim, seed, host), gqe_(config) {}

sdk::AlgorithmInfo Gqe::info() const {
  sdk::AlgorithmInfo i = Sac::info();
  i.seq_len = gqe_.n;
  return i;
}

void Gqe::compute_target(const siglab_batch& b) {
  const int rows = static_cast<int>(b.n * b.seq_len);
  // The soft value of each distinct next state of a valid step, once (bootstrap_rows.hpp); the
  // invalid steps after a window's end are never read by the target and get 0.
  bootstrap_.gather(b);
  if (bootstrap_.count() > 0) soft_values(bootstrap_.states());
  bootstrap_.scatter(next_value_.data(), row_values_);
  y_.resize(1, static_cast<int>(b.n));
  const auto span_of = [rows](const auto* p) { return std::span(p, static_cast<std::size_t>(rows)); };
  rl::lambda_return_target(span_of(b.reward), span_of(b.mask), span_of(b.valid), span_of(row_values_.data()),
                           config_.mcac ? span_of(b.mc_return) : std::span<const float>{}, b.seq_len,
                           rl::LambdaOptions{config_.gamma, gqe_.lambda, config_.mcac}, {y_.data(), b.n});
}

}  // namespace siglab::algorithms
