// The interaction schedule (host side): the agent steps the real env every timestep until the
// switch, then f_less env steps per timestep (one every 1/f_less timesteps), as the paper's
// section 4.2 has it. "never" always interacts; "fixed" switches at a given timestep; "adaptive"
// when the generator reports switch_ready. The switch-back guard (off by default) returns to full
// interaction when the generator withdraws its readiness for long enough, or when evaluation
// success falls after the switch; a run may then switch again (adaptive, on fresh readiness).
#pragma once

#include <siglab/base/bytes.hpp>
#include <siglab/run/run_config.hpp>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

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
  bool should_switch(int64_t t, bool generator_ready) {
    if (switched_at_ >= 0) return false;
    if (switched_back_) {
      // A new switch needs readiness earned again: 0 first, then 1 (a latched flag never does).
      if (!generator_ready) fresh_ = true;
      return config_.mode == "adaptive" && fresh_ && generator_ready;
    }
    if (config_.mode == "fixed") return t >= config_.switch_at;
    if (config_.mode == "adaptive") return generator_ready;
    return false;
  }
  // success_before: the success rate of the last evaluation before the switch, if there was one.
  void switch_now(int64_t t, std::optional<double> success_before = std::nullopt) {
    switched_at_ = t;
    if (first_switch_ < 0) first_switch_ = t;
    not_ready_ = 0;
    success_at_switch_ = success_before.value_or(std::nan(""));
  }

  // Why the guard takes the run back to full interaction at timestep t, or "" when it does not.
  // ready: the generator's switch_ready now; new_success: an evaluation's success rate when one
  // was completed since the last call.
  std::string should_switch_back(bool ready, std::optional<double> new_success) {
    if (switched_at_ < 0) return {};
    not_ready_ = ready ? 0 : not_ready_ + 1;
    if (config_.switch_back_after > 0 && not_ready_ >= config_.switch_back_after)
      return "switch_ready read 0 for " + std::to_string(not_ready_) + " timesteps";
    if (config_.switch_back_drop > 0 && new_success) {
      if (std::isnan(success_at_switch_)) {
        success_at_switch_ = *new_success;  // no evaluation before the switch: the first after it is the reference
      } else if (success_at_switch_ - *new_success >= config_.switch_back_drop - 1e-12) {
        return "evaluation success fell from " + std::to_string(success_at_switch_) + " to " + std::to_string(*new_success);
      }
    }
    return {};
  }
  void switch_back() {
    switched_at_ = -1;
    switched_back_ = true;
    fresh_ = false;
    credit_ = 0.0;
  }

  int64_t switched_at() const { return first_switch_; }  // the first switch (T_sig); -1 before it
  bool reduced() const { return switched_at_ >= 0; }     // interacting at f_less now
  double interaction_rate() const { return switched_at_ < 0 ? 1.0 : config_.f_less; }

  // Checkpoints: the switch state and the credit counter are all that changes.
  void save(nn::ByteWriter& w) const {
    w.put(switched_at_);
    w.put(credit_);
    w.put(first_switch_);
    w.put(not_ready_);
    w.put(success_at_switch_);
    w.put<uint8_t>(switched_back_);
    w.put<uint8_t>(fresh_);
  }
  void load(nn::ByteReader& r) {
    switched_at_ = r.get<int64_t>();
    credit_ = r.get<double>();
    first_switch_ = r.get<int64_t>();
    not_ready_ = r.get<int64_t>();
    success_at_switch_ = r.get<double>();
    switched_back_ = r.get<uint8_t>() != 0;
    fresh_ = r.get<uint8_t>() != 0;
  }

 private:
  ScheduleConfig config_;
  int64_t switched_at_ = -1;   // the switch in force; -1 while interacting fully
  double credit_ = 0.0;
  int64_t first_switch_ = -1;
  int64_t not_ready_ = 0;      // timesteps in a row with switch_ready 0 since the switch
  double success_at_switch_ = std::nan("");
  bool switched_back_ = false, fresh_ = false;
};

}  // namespace siglab::run
