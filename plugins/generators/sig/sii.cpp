#include "sii.hpp"

#include <algorithm>
#include <cmath>

namespace siglab::sig {

bool Sii::observe(double l_ssg) {
  const bool first = !l0_;
  if (first) l0_ = l_ssg;
  last_ = l_ssg;
  stats_.add(l_ssg);
  // Eq. 14: the condition must hold at every one of the last K timesteps.
  if (stats_.mean() < o_.eps && stats_.stddev() < o_.tau) ++streak_;
  else streak_ = 0;
  if (streak_ >= o_.k_consecutive) ready_ = true;
  return first;
}

double Sii::progress(double loss, double l0) {
  if (!(l0 > 0.0) || !std::isfinite(l0) || !std::isfinite(loss)) return 0.0;
  return std::clamp(1.0 - loss / l0, 0.0, 1.0);
}

uint32_t Sii::horizon_for(double loss, double l0, uint32_t h_env) {
  // floor(h_env (1 - L/l0)) computed as written, then clamped: progress() is already in [0, 1].
  return uint32_t(std::floor(double(h_env) * progress(loss, l0)));
}

float Sii::ratio_for(double loss, double l0, float r_max) { return float(double(r_max) * progress(loss, l0)); }

void Sii::save(nn::ByteWriter& w) const {
  stats_.save(w);
  w.put<uint8_t>(l0_ ? 1 : 0);
  w.put(l0_.value_or(0.0));
  w.put(last_);
  w.put(streak_);
  w.put<uint8_t>(ready_ ? 1 : 0);
}

void Sii::load(nn::ByteReader& r) {
  stats_.load(r);
  const bool has_l0 = r.get<uint8_t>() != 0;
  const double l0 = r.get<double>();
  l0_ = has_l0 ? std::optional<double>(l0) : std::nullopt;
  last_ = r.get<double>();
  streak_ = r.get<int64_t>();
  ready_ = r.get<uint8_t>() != 0;
}

}  // namespace siglab::sig
