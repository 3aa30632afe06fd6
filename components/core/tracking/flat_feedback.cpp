#include "core/tracking/flat_feedback.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vtt::tracking {

void check_feedback_settings(const FeedbackSettings& s) {
  auto fail = [](const char* what, double value) {
    std::ostringstream os;
    os << "feedback settings: " << what << " (got " << value << ")";
    throw std::invalid_argument(os.str());
  };
  // s^2 + k1 s + k0 has both roots in the open left half plane iff k0 > 0 and k1 > 0.
  if (!(s.k0 > 0.0) || !std::isfinite(s.k0))
    fail("k0 must be > 0 for s^2 + k1 s + k0 to be Hurwitz", s.k0);
  if (!(s.k1 > 0.0) || !std::isfinite(s.k1))
    fail("k1 must be > 0 for s^2 + k1 s + k0 to be Hurwitz", s.k1);
  if (!(s.min_speed > 0.0) || !std::isfinite(s.min_speed))
    fail("min_speed must be > 0", s.min_speed);
  if (!(s.max_speed >= s.min_speed) || !std::isfinite(s.max_speed)) {
    fail("max_speed must be finite and >= min_speed", s.max_speed);
  }
  if (!(s.max_turn_rate > 0.0) || !std::isfinite(s.max_turn_rate)) {
    fail("max_turn_rate must be finite and > 0", s.max_turn_rate);
  }
}

FlatFeedback::FlatFeedback(const FeedbackSettings& settings) : settings_(settings) {
  check_feedback_settings(settings_);
}

std::array<double, 2> FlatFeedback::omega(const FlatState& x,
                                          const FlatReference& r) const noexcept {
  const double c = std::cos(x.theta);
  const double s = std::sin(x.theta);
  const std::array<double, 2> dz = {x.v * c, x.v * s};
  std::array<double, 2> w{};
  for (int k = 0; k < 2; ++k) {
    w[k] = r.ddz[k] - settings_.k1 * (dz[k] - r.dz[k]) - settings_.k0 * (x.z[k] - r.z[k]);
  }
  return w;
}

Control FlatFeedback::control(const FlatState& x, const FlatReference& r,
                              double period_s) const noexcept {
  const auto w = omega(x, r);
  const double c = std::cos(x.theta);
  const double s = std::sin(x.theta);
  const double dv = w[0] * c + w[1] * s;        // v' = omega . e
  const double lateral = -w[0] * s + w[1] * c;  // omega . e_perp
  Control out;
  // Compensator: integrate v' over the period from the floored state (anti-windup: the state
  // never leaves [min_speed, max_speed], so the law resumes at once after saturation).
  const double v_state = std::max(x.v, settings_.min_speed);
  out.v = std::clamp(v_state + dv * period_s, settings_.min_speed, settings_.max_speed);
  // u = (omega . e_perp) / v with v the compensator state (design.md), not the integrated speed.
  out.u = std::clamp(lateral / v_state, -settings_.max_turn_rate, settings_.max_turn_rate);
  return out;
}

}  // namespace vtt::tracking
