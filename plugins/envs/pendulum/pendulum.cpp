// Pendulum: Gymnasium's Pendulum-v1 dynamics, the classic task with a known answer that every
// algorithm is checked on before the sparse tasks (docs/results.md).
#include <siglab/sdk/config.hpp>
#include <siglab/sdk/plugin.hpp>
#include <siglab/sdk/random.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace {

class Pendulum final : public siglab::sdk::Env {
 public:
  static constexpr const char* name = "pendulum";
  static constexpr const char* version = "1.0.0";
  static constexpr const char* description =
      "Gymnasium Pendulum-v1: swing up and balance, obs (cos, sin, thdot), torque in [-2,2], 200 steps";
  static constexpr const char* config_schema = R"({
    "type": "object", "additionalProperties": false,
    "properties": {
      "g": {"type": "number", "default": 10.0, "minimum": 0, "description": "gravity [m/s^2]"},
      "horizon": {"type": "integer", "default": 200, "minimum": 1, "maximum": 100000, "description": "steps per episode"}
    }})";

  explicit Pendulum(const siglab::sdk::Context& ctx)
      : g_(siglab::sdk::ConfigReader(ctx.config(), name, config_schema).get<double>("g")),
        horizon_(siglab::sdk::ConfigReader(ctx.config(), name, config_schema).get<uint32_t>("horizon")) {}

  siglab::sdk::EnvSpec spec() const override {
    siglab::sdk::EnvSpec s;
    s.obs_dim = 3;
    s.act_dim = 1;
    s.horizon = horizon_;
    s.act_low = {-kMaxTorque};
    s.act_high = {kMaxTorque};
    s.control_dt = kDt;
    s.bound_obs(0, 2, -1.0f, 1.0f);  // cos, sin
    s.bound_obs(2, 1, -float(kMaxSpeed), float(kMaxSpeed));
    return s;
  }

  void reset(uint64_t seed, std::span<float> obs) override {
    rng_.reseed(seed);
    theta_ = rng_.uniform(-std::numbers::pi, std::numbers::pi);
    theta_dot_ = rng_.uniform(-1.0, 1.0);
    steps_ = 0;
    started_ = true;
    observe(obs);
  }

  siglab::sdk::StepResult step(std::span<const float> act, std::span<float> next_obs) override {
    if (!started_) throw siglab::sdk::Error(SIGLAB_E_BAD_STATE, "step before reset");
    if (steps_ >= horizon_) throw siglab::sdk::Error(SIGLAB_E_BAD_STATE, "step after the episode ended");
    const double u = std::clamp(static_cast<double>(act[0]), -double(kMaxTorque), double(kMaxTorque));
    const double th = angle_normalize(theta_);
    const double cost = th * th + 0.1 * theta_dot_ * theta_dot_ + 0.001 * u * u;
    // Gymnasium integrates velocity first, then angle with the new velocity (semi-implicit Euler).
    theta_dot_ += (3.0 * g_ / (2.0 * kLength) * std::sin(theta_) + 3.0 / (kMass * kLength * kLength) * u) * kDt;
    theta_dot_ = std::clamp(theta_dot_, -kMaxSpeed, kMaxSpeed);
    theta_ += theta_dot_ * kDt;
    ++steps_;
    observe(next_obs);
    siglab::sdk::StepResult r;
    r.reward = static_cast<float>(-cost);
    r.truncated = steps_ >= horizon_;
    return r;
  }

  std::vector<uint8_t> save_state() const override {
    std::vector<uint8_t> bytes(sizeof(State));
    const State s{theta_, theta_dot_, steps_, started_};
    std::memcpy(bytes.data(), &s, sizeof s);
    return bytes;
  }
  void load_state(std::span<const uint8_t> bytes) override {
    if (bytes.size() != sizeof(State)) throw siglab::sdk::Error(SIGLAB_E_INVALID_ARGUMENT, "pendulum state: wrong size");
    State s;
    std::memcpy(&s, bytes.data(), sizeof s);
    theta_ = s.theta;
    theta_dot_ = s.theta_dot;
    steps_ = s.steps;
    started_ = s.started;
  }

 private:
  struct State {
    double theta, theta_dot;
    uint32_t steps;
    bool started;
  };
  static constexpr float kMaxTorque = 2.0f;
  static constexpr double kMaxSpeed = 8.0, kDt = 0.05, kMass = 1.0, kLength = 1.0;

  static double angle_normalize(double x) {
    return std::fmod(std::fmod(x + std::numbers::pi, 2 * std::numbers::pi) + 2 * std::numbers::pi,
                     2 * std::numbers::pi) - std::numbers::pi;
  }
  void observe(std::span<float> obs) const {
    obs[0] = static_cast<float>(std::cos(theta_));
    obs[1] = static_cast<float>(std::sin(theta_));
    obs[2] = static_cast<float>(theta_dot_);
  }

  double g_;
  uint32_t horizon_;
  siglab::sdk::Rng rng_;
  double theta_ = 0.0, theta_dot_ = 0.0;
  uint32_t steps_ = 0;
  bool started_ = false;
};

}  // namespace

SIGLAB_PLUGIN("siglab-pendulum", "1.0.0", Pendulum)
