#pragma once
/// Endogenous dynamic feedback for the Dubins car through its flat output z = (x, y)
/// (paper, Definition 2, with the corrections of design.md).
///
/// Differentiating z' = v (cos theta, sin theta) once gives z'' = v' e + v u e_perp with
/// e = (cos theta, sin theta), e_perp = (-sin theta, cos theta). Setting z'' = omega and solving:
///   v' = omega . e,   u = (omega . e_perp) / v,
///   omega = z_d'' - k1 (z' - z_d') - k0 (z - z_d),
/// so the flat error obeys e'' + k1 e' + k0 e = 0, which is stable iff s^2 + k1 s + k0 is
/// Hurwitz, i.e. k0 > 0 and k1 > 0 (the paper's Definition 2 writes the polynomial with a sign
/// error). The speed v is the compensator's state: the controller integrates v' over one control
/// period (zero-order hold) and commands the result.
///
/// Near v = 0 the law is singular (u = .../v). Defined behaviour: while tracking, the commanded
/// speed never drops below `min_speed` (> 0) and the division uses max(v, min_speed), so u is
/// always finite; both controls are then clamped to the actuator bounds. Stopping is not done by
/// this law but by the tracker's explicit, separately validated stop command (v = u = 0).
#include <array>

#include "core/tracking/hermite_spline.hpp"

namespace vtt::tracking {

/// Gains of s^2 + k1 s + k0 and the actuation limits the law respects.
struct FeedbackSettings {
  double k0 = 4.0;             ///< [1/s^2], > 0
  double k1 = 4.0;             ///< [1/s], > 0 (k1^2 = 4 k0: critically damped)
  double min_speed = 0.05;     ///< [m/s], > 0: floor of the commanded speed while tracking
  double max_speed = 1.0;      ///< [m/s], >= min_speed: actuator bound on v
  double max_turn_rate = 1.0;  ///< [rad/s], > 0: actuator bound |u| <= max_turn_rate
};

/// Throws std::invalid_argument naming the offending value if the gains are not Hurwitz
/// (k0 <= 0 or k1 <= 0, or not finite) or the limits are inconsistent.
void check_feedback_settings(const FeedbackSettings& s);

/// The robot's flat state as the controller sees it: position, heading, compensator speed.
struct FlatState {
  std::array<double, 2> z{};  ///< [m]
  double theta = 0.0;         ///< [rad]
  double v = 0.0;             ///< [m/s] compensator state (speed of the command in force)
};

/// A control pair (v [m/s], u [rad/s]).
struct Control {
  double v = 0.0;
  double u = 0.0;
};

class FlatFeedback {
 public:
  /// Checks the settings (see check_feedback_settings).
  explicit FlatFeedback(const FeedbackSettings& settings);

  /// omega of the law for state x and reference r [m/s^2].
  std::array<double, 2> omega(const FlatState& x, const FlatReference& r) const noexcept;
  /// The command for the next control period of length period_s > 0: the compensator speed
  /// integrated over the period, and u from omega; both clamped to the limits.
  Control control(const FlatState& x, const FlatReference& r, double period_s) const noexcept;

  const FeedbackSettings& settings() const noexcept { return settings_; }

 private:
  FeedbackSettings settings_;
};

}  // namespace vtt::tracking
