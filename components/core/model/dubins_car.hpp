#pragma once
// The Dubins car (paper, section 3.2) with bounded actuation disturbance:
//   x' = v cos(theta),  y' = v sin(theta),  theta' = u,
//   applied speed v = v_cmd (1 + d) with |d| <= dv, applied turn rate u = u_cmd + e, |e| <= du.
// State (x [m], y [m], theta [rad]); parameters p = (v_cmd [m/s], u_cmd [rad/s], d [1], e [rad/s]),
// all constant over one integration (one control period). Flat output z = (x, y).
#include <Eigen/Core>
#include <cmath>
#include <span>
#include <string>

#include "core/model/model.hpp"

namespace vtt {

class DubinsCar final : public ModelBase<DubinsCar> {
 public:
  /// Indices into the state and parameter vectors.
  static constexpr int kX = 0, kY = 1, kTheta = 2;
  static constexpr int kSpeed = 0, kTurnRate = 1, kSpeedDisturbance = 2, kTurnDisturbance = 3;
  static constexpr int kStateDim = 3, kParamDim = 4;

  int state_dimension() const override { return kStateDim; }
  int parameter_dimension() const override { return kParamDim; }
  std::string name() const override { return "dubins_car"; }

  template <class S>
  void rhs_impl(std::span<const S> x, std::span<const S> p, std::span<S> dx) const {
    using std::cos;
    using std::sin;
    const S v = p[kSpeed] * (1.0 + p[kSpeedDisturbance]);
    dx[kX] = v * cos(x[kTheta]);
    dx[kY] = v * sin(x[kTheta]);
    dx[kTheta] = p[kTurnRate] + p[kTurnDisturbance];
  }

  /// Parameter box for commands v_cmd, u_cmd (intervals allowed) and disturbance bounds
  /// dv >= 0 (relative speed error), du >= 0 [rad/s] (absolute turn-rate error).
  static Eigen::Matrix<Interval, kParamDim, 1> parameter_box(const Interval& v_cmd,
                                                             const Interval& u_cmd, double dv,
                                                             double du);

  /// Closed-form flow under constant applied speed v and turn rate u (not validated; the
  /// independent reference for tests and the plant simulation). Uses
  /// sin(a + b) - sin(a) = 2 cos(a + b/2) sin(b/2), so that u -> 0 needs no special case
  /// beyond the series of sin(w)/w. T is double or long double.
  template <class T>
  static Eigen::Matrix<T, 3, 1> flow(const Eigen::Matrix<T, 3, 1>& x0, T v, T u, T t) {
    using std::cos;
    using std::sin;
    const T w = u * t / 2;
    const T mid_angle = x0[kTheta] + w;
    const T chord = v * t * sinc(w);  // distance between start and end point
    Eigen::Matrix<T, 3, 1> x;
    x[kX] = x0[kX] + chord * cos(mid_angle);
    x[kY] = x0[kY] + chord * sin(mid_angle);
    x[kTheta] = x0[kTheta] + u * t;
    return x;
  }

  /// sin(w) / w, by its series where the quotient loses accuracy.
  template <class T>
  static T sinc(T w) {
    using std::fabs;
    using std::sin;
    if (fabs(w) < T(1e-4)) {
      const T w2 = w * w;  // error of the truncated series < w^6 / 5040 < 2e-28
      return 1 - w2 / 6 * (1 - w2 / 20);
    }
    return sin(w) / w;
  }

  // ---- flatness: z = (x, y); z_derivatives = [z1, z2, z1', z2', z1'', z2''] ----------------
  int flat_dimension() const override { return 2; }
  int flat_derivative_order() const override { return 2; }
  int control_dimension() const override { return 2; }  // (v, u)
  void flat_output(std::span<const double> x, std::span<double> z) const override;
  void flat_output(std::span<const Interval> x, std::span<Interval> z) const override;
  /// theta = atan2(z2', z1'); false if z' = 0 (double) or 0 in [z'] (Interval).
  bool state_from_flat(std::span<const double> z_derivatives, std::span<double> x) const override;
  bool state_from_flat(std::span<const Interval> z_derivatives,
                       std::span<Interval> x) const override;
  /// v = |z'|, u = (z1' z2'' - z2' z1'') / |z'|^2; false where v = 0 (singular).
  bool controls_from_flat(std::span<const double> z_derivatives,
                          std::span<double> u) const override;
  bool controls_from_flat(std::span<const Interval> z_derivatives,
                          std::span<Interval> u) const override;
};

}  // namespace vtt
