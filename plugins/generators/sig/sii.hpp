// SII, self-adaptive imagination inference (paper 4.2): from L_ssg of each SSG update,
//   l0 = L_ssg of the first update,
//   H_sig = floor(h_env (1 - L_ssg/l0)) in [0, h_env]           (eq. 11)
//   R_sig = r_max (1 - L_ssg/l0) in [0, r_max]                  (eq. 12)
//   mu_t, sigma_t of L_ssg (LossStats)                           (eq. 13)
//   switch ready once mu < eps and sigma < tau held K timesteps in a row (eq. 14); it stays
//   ready from then on (the host switches once).
#pragma once

#include "loss_stats.hpp"

#include <cstdint>
#include <optional>

namespace siglab::sig {

// Every field set by the caller: the plugin takes them from SigConfig, whose values come from the
// schema (sig_config.cpp), the one place SIG's defaults are written.
struct SiiOptions {
  uint32_t h_env{};
  float r_max{};
  double eps{}, tau{};
  int64_t k_consecutive{};
  int64_t loss_window{};
};

class Sii {
 public:
  explicit Sii(const SiiOptions& o) : o_(o), stats_(o.loss_window) {}

  // One timestep's L_ssg. Returns true on the first call (l0 was just set).
  bool observe(double l_ssg);

  std::optional<double> l0() const { return l0_; }
  double last_loss() const { return last_; }
  double mean() const { return stats_.mean(); }
  double stddev() const { return stats_.stddev(); }
  int64_t streak() const { return streak_; }
  bool switch_ready() const { return ready_; }
  // Both 0 before the first update.
  uint32_t horizon() const { return l0_ ? horizon_for(last_, *l0_, o_.h_env) : 0u; }
  float ratio() const { return l0_ ? ratio_for(last_, *l0_, o_.r_max) : 0.0f; }

  // 1 - L/l0 clamped to [0, 1] (0 when l0 is not a positive number).
  static double progress(double loss, double l0);
  static uint32_t horizon_for(double loss, double l0, uint32_t h_env);
  static float ratio_for(double loss, double l0, float r_max);

  void save(nn::ByteWriter& w) const;
  void load(nn::ByteReader& r);

 private:
  SiiOptions o_;
  LossStats stats_;
  std::optional<double> l0_;
  double last_ = 0.0;
  int64_t streak_ = 0;
  bool ready_ = false;
};

}  // namespace siglab::sig
