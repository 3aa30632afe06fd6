#pragma once
/// Cubic Hermite spline in the flat-output plane (paper, Definition 3), parameterised by time.
///
/// The spline is a reference for the feedback law, never a safety argument: the safety verdict of
/// a command always comes from the validated integration of the plant (design.md). The spline is
/// the polynomial with the double coefficients computed by the constructor, so its interval
/// enclosure over a time interval (Horner's scheme in interval arithmetic) is exact for the spline
/// itself: no interpolation error term is involved (the paper's eq. 9 would bound the distance to
/// an unknown interpolated function, which the tracker does not need).
#include <array>

#include "core/interval/interval.hpp"

namespace vtt::tracking {

/// A point of the flat output plane and its first two time derivatives.
struct FlatReference {
  std::array<double, 2> z{};    ///< position [m]
  std::array<double, 2> dz{};   ///< velocity [m/s]
  std::array<double, 2> ddz{};  ///< acceleration [m/s^2]
};

class HermiteSpline {
 public:
  /// Spline with P(0) = p0, P'(0) = m0, P(duration) = p1, P'(duration) = m1.
  /// Preconditions: duration > 0 and finite, all inputs finite; throws std::invalid_argument.
  HermiteSpline(std::array<double, 2> p0, std::array<double, 2> m0, std::array<double, 2> p1,
                std::array<double, 2> m1, double duration_s);

  /// Duration [s] of the spline.
  double duration() const noexcept { return duration_; }
  /// Position, velocity and acceleration at time s [s] after the spline start. s < 0 is read
  /// as 0; after the duration the spline is continued along its end velocity
  /// (z = P(D) + m1 (s - D), zero acceleration), so the reference keeps moving in the tube's
  /// direction, or rests at the end point when m1 = 0.
  FlatReference at(double s) const noexcept;
  /// Enclosure of the position over the time interval s (a subset of [0, duration]), component
  /// by component, by Horner's scheme with outward rounding. Sound for the polynomial.
  std::array<Interval, 2> enclose(const Interval& s) const noexcept;
  /// Enclosure of the velocity P'(s) over the time interval s (a subset of [0, duration]).
  std::array<Interval, 2> enclose_velocity(const Interval& s) const noexcept;

  /// End point and end velocity as given to the constructor.
  const std::array<double, 2>& end_point() const noexcept { return p1_; }
  const std::array<double, 2>& end_velocity() const noexcept { return m1_; }

 private:
  // P_k(s) = c_[k][0] + c_[k][1] s + c_[k][2] s^2 + c_[k][3] s^3, for k = 0 (z1), 1 (z2).
  std::array<std::array<double, 4>, 2> c_{};
  std::array<double, 2> p1_{};
  std::array<double, 2> m1_{};
  double duration_;
};

}  // namespace vtt::tracking
