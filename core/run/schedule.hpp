// The interaction schedule (host side): the agent steps the real env every timestep until the
// switch, then f_less env steps per timestep (one every 1/f_less timesteps), spec/sig.md.
// "never" always interacts; "fixed" switches at a given timestep; "adaptive" when the generator
// reports switch_ready.
#pragma once

#include "nn/bytes.hpp"
#include "run/run_config.hpp"

#include <cstdint>

namespace siglab::run {

class InteractionSchedule {
 public:
  explicit InteractionSchedule(const ScheduleConfig& c) : config_(c) {}

  // Whether timestep t steps the env. Call once per timestep, in order.
  bool interacts() {
    if (switched_at_ < 0) return true;
    // A deterministic credit counter: exactly floor(f_less * k) env steps in k timesteps.
    credit_ += config_.f_less;
    if (credit_ >= 1.0) {
      credit_ -= 1.0;
      return true;
    }
    return false;
  }
  // Whether the switch happens now, given the generator's readiness at timestep t.
  bool should_switch(int64_t t, bool generator_ready) const {
    if (switched_at_ >= 0) return false;
    if (config_.mode == "fixed") return t >= config_.switch_at;
    if (config_.mode == "adaptive") return generator_ready;
    return false;
  }
  void switch_now(int64_t t) { switched_at_ = t; }
  int64_t switched_at() const { return switched_at_; }  // -1 before the switch
  double interaction_rate() const { return switched_at_ < 0 ? 1.0 : config_.f_less; }

  // Checkpoints: the switch and the credit counter are all that changes.
  void save(nn::ByteWriter& w) const {
    w.put(switched_at_);
    w.put(credit_);
  }
  void load(nn::ByteReader& r) {
    switched_at_ = r.get<int64_t>();
    credit_ = r.get<double>();
  }

 private:
  ScheduleConfig config_;
  int64_t switched_at_ = -1;
  double credit_ = 0.0;
};

}  // namespace siglab::run
