#include "core/plant/pose_sensor.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/interval/rounding.hpp"

namespace vtt::plant {

std::string_view to_string(SensorMode mode) {
  return mode == SensorMode::kCorner ? "corner" : "uniform";
}

std::optional<SensorMode> sensor_mode_named(std::string_view name) {
  if (name == "uniform") return SensorMode::kUniform;
  if (name == "corner") return SensorMode::kCorner;
  return std::nullopt;
}

PoseSensor::PoseSensor(SensorBounds bounds, std::uint64_t seed, SensorMode mode)
    : bounds_(bounds), mode_(mode), engine_(seed) {
  for (double h : {bounds.hx, bounds.hy, bounds.htheta}) {
    if (!(h > 0.0) || !std::isfinite(h)) {
      std::ostringstream os;
      os << "PoseSensor: half-widths must be finite and > 0, got (" << bounds.hx << ", "
         << bounds.hy << ", " << bounds.htheta << ")";
      throw std::invalid_argument(os.str());
    }
  }
}

namespace {

/// The largest double <= x and the smallest double >= x.
double down(long double x) {
  const auto d = static_cast<double>(x);
  return static_cast<long double>(d) > x ? rounding::next_down(d) : d;
}
double up(long double x) {
  const auto d = static_cast<double>(x);
  return static_cast<long double>(d) < x ? rounding::next_up(d) : d;
}

}  // namespace

StateBox PoseSensor::measure(const Eigen::Vector3d& truth) {
  return measure(Eigen::Matrix<long double, 3, 1>(truth.cast<long double>()));
}

StateBox PoseSensor::measure(const Eigen::Matrix<long double, 3, 1>& truth) {
  const std::array<double, 3> h = {bounds_.hx, bounds_.hy, bounds_.htheta};
  StateBox box;
  for (int i = 0; i < 3; ++i) {
    const long double t = truth[i];
    if (mode_ == SensorMode::kCorner) {
      // [down(t), down(t) + 2h] or [up(t) - 2h, up(t)]: the bound at the truth is the double at
      // (or next to) it, the other rounded outward; 2h is exact.
      const double w = 2.0 * h[i];
      box(i) = (engine_() & 1U) != 0 ? Interval(down(t)) + Interval(0.0, w)
                                     : Interval(up(t)) + Interval(-w, 0.0);
    } else {
      const double u01 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;  // [0, 1)
      // Offset strictly inside (-h, h): the 1 - 1e-9 factor keeps the centre's rounding error
      // from pushing the truth outside.
      const double offset = (2.0 * u01 - 1.0) * h[i] * (1.0 - 1e-9);
      box(i) = Interval(static_cast<double>(t + offset)) + Interval(-h[i], h[i]);  // outward
    }
    if (!(box(i).lower() <= t && t <= box(i).upper())) {
      // Cannot happen (see above); a box that misses the truth would be a lie.
      std::ostringstream os;
      os.precision(21);
      os << "PoseSensor: enclosure " << box(i) << " misses the true value " << t;
      throw std::logic_error(os.str());
    }
  }
  return box;
}

}  // namespace vtt::plant
