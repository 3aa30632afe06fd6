#include "core/tracking/hermite_spline.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vtt::tracking {

namespace {
bool finite2(const std::array<double, 2>& a) { return std::isfinite(a[0]) && std::isfinite(a[1]); }
}  // namespace

HermiteSpline::HermiteSpline(std::array<double, 2> p0, std::array<double, 2> m0,
                             std::array<double, 2> p1, std::array<double, 2> m1, double duration_s)
    : p1_(p1), m1_(m1), duration_(duration_s) {
  if (!(duration_s > 0.0) || !std::isfinite(duration_s) || !finite2(p0) || !finite2(m0) ||
      !finite2(p1) || !finite2(m1)) {
    std::ostringstream os;
    os << "HermiteSpline: need a finite duration > 0 and finite end points, got duration "
       << duration_s << " p0 (" << p0[0] << ", " << p0[1] << ") p1 (" << p1[0] << ", " << p1[1]
       << ")";
    throw std::invalid_argument(os.str());
  }
  // Definition 3 with t = s / D expanded into monomials of s:
  // P(s) = p0 + m0 s + (3 (p1 - p0) / D - 2 m0 - m1) s^2 / D + (2 (p0 - p1) / D + m0 + m1) s^3 /
  // D^2.
  const double d = duration_s;
  for (int k = 0; k < 2; ++k) {
    const double slope = (p1[k] - p0[k]) / d;
    c_[k][0] = p0[k];
    c_[k][1] = m0[k];
    c_[k][2] = (3.0 * slope - 2.0 * m0[k] - m1[k]) / d;
    c_[k][3] = (-2.0 * slope + m0[k] + m1[k]) / (d * d);
  }
}

FlatReference HermiteSpline::at(double s) const noexcept {
  FlatReference r;
  if (s > duration_) {
    // Past the end: continue along the end velocity, so that the reference keeps moving in the
    // tube's direction (or rests at the end point when the end velocity is zero).
    const FlatReference end = at(duration_);
    for (int k = 0; k < 2; ++k) {
      r.z[k] = end.z[k] + m1_[k] * (s - duration_);
      r.dz[k] = m1_[k];
      r.ddz[k] = 0.0;
    }
    return r;
  }
  if (s < 0.0) s = 0.0;
  for (int k = 0; k < 2; ++k) {
    const auto& c = c_[k];
    r.z[k] = ((c[3] * s + c[2]) * s + c[1]) * s + c[0];
    r.dz[k] = (3.0 * c[3] * s + 2.0 * c[2]) * s + c[1];
    r.ddz[k] = 6.0 * c[3] * s + 2.0 * c[2];
  }
  return r;
}

std::array<Interval, 2> HermiteSpline::enclose(const Interval& s) const noexcept {
  std::array<Interval, 2> out;
  for (int k = 0; k < 2; ++k) {
    const auto& c = c_[k];
    out[k] = ((Interval(c[3]) * s + c[2]) * s + c[1]) * s + c[0];
  }
  return out;
}

std::array<Interval, 2> HermiteSpline::enclose_velocity(const Interval& s) const noexcept {
  std::array<Interval, 2> out;
  for (int k = 0; k < 2; ++k) {
    const auto& c = c_[k];
    out[k] = (Interval(3.0) * c[3] * s + Interval(2.0) * c[2]) * s + c[1];
  }
  return out;
}

}  // namespace vtt::tracking
