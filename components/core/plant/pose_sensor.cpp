#include "core/plant/pose_sensor.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vtt::plant {

PoseSensor::PoseSensor(SensorBounds bounds, std::uint64_t seed) : bounds_(bounds), engine_(seed) {
  for (double h : {bounds.hx, bounds.hy, bounds.htheta}) {
    if (!(h > 0.0) || !std::isfinite(h)) {
      std::ostringstream os;
      os << "PoseSensor: half-widths must be finite and > 0, got (" << bounds.hx << ", "
         << bounds.hy << ", " << bounds.htheta << ")";
      throw std::invalid_argument(os.str());
    }
  }
}

StateBox PoseSensor::measure(const Eigen::Vector3d& truth) {
  const std::array<double, 3> h = {bounds_.hx, bounds_.hy, bounds_.htheta};
  StateBox box;
  for (int i = 0; i < 3; ++i) {
    const double u01 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;  // [0, 1)
    // Offset strictly inside (-h, h): the 1 - 1e-9 factor keeps the centre's rounding error
    // from pushing the truth outside.
    const double offset = (2.0 * u01 - 1.0) * h[i] * (1.0 - 1e-9);
    const Interval centre(truth[i] + offset);
    box(i) = centre + Interval(-h[i], h[i]);  // outward rounded
    if (!box(i).contains(truth[i])) {
      // Cannot happen with the factor above; a box that misses the truth would be a lie.
      std::ostringstream os;
      os << "PoseSensor: enclosure " << box(i) << " misses the true value " << truth[i];
      throw std::logic_error(os.str());
    }
  }
  return box;
}

}  // namespace vtt::plant
