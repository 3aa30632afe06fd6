#include "core/tracking/tracker_settings.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vtt::tracking {

void check_tracker_settings(const TrackerSettings& s) {
  auto fail = [](const char* field, const char* rule, double value) {
    std::ostringstream os;
    os << "tracker settings: " << field << " must be " << rule << " (got " << value << ")";
    throw std::invalid_argument(os.str());
  };
  if (!(s.control_period_s > 0.0) || !std::isfinite(s.control_period_s)) {
    fail("control_period_s", "finite and > 0", s.control_period_s);
  }
  if (!(s.horizon_s >= s.control_period_s) || !std::isfinite(s.horizon_s)) {
    fail("horizon_s", ">= control_period_s", s.horizon_s);
  }
  for (double h : s.shorter_horizons_s) {
    if (!(h >= s.control_period_s && h < s.horizon_s)) {
      fail("each of shorter_horizons_s", "in [control_period_s, horizon_s)", h);
    }
  }
  if (!(s.stop_horizon_s > 0.0) || !std::isfinite(s.stop_horizon_s)) {
    fail("stop_horizon_s", "finite and > 0", s.stop_horizon_s);
  }
  if (!(s.replan_distance_m > 0.0)) fail("replan_distance_m", "> 0", s.replan_distance_m);
  if (!(s.replan_remaining_s >= 0.0)) fail("replan_remaining_s", ">= 0", s.replan_remaining_s);
  if (s.locator.window_ahead < 1) {
    fail("locator.window_ahead", ">= 1", static_cast<double>(s.locator.window_ahead));
  }
  if (!(s.unknown_command_s >= 0.0) || !std::isfinite(s.unknown_command_s)) {
    fail("unknown_command_s", "finite and >= 0", s.unknown_command_s);
  }
  if (s.unknown_command_s > 0.0 && !s.uncertain_prefix) {
    fail("unknown_command_s", "0 unless uncertain_prefix is set", s.unknown_command_s);
  }
  if (s.unknown_speed.is_empty() || !s.unknown_speed.is_bounded() ||
      s.unknown_turn_rate.is_empty() || !s.unknown_turn_rate.is_bounded()) {
    fail("unknown_speed and unknown_turn_rate", "bounded, non-empty intervals",
         s.unknown_speed.upper());
  }
  check_feedback_settings(s.feedback);
}

}  // namespace vtt::tracking
