#pragma once
/// The plant's pose sensor: a box guaranteed to contain the true state, not centred on it
/// (the box is offset randomly inside the sensor bounds, as a real localisation would be).
#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "core/tube/tube.hpp"

namespace vtt::plant {

/// Half-widths of the pose enclosure: x [m], y [m], theta [rad]; all > 0.
struct SensorBounds {
  double hx = 0.02;
  double hy = 0.02;
  double htheta = 0.01;
};

class PoseSensor {
 public:
  /// Throws std::invalid_argument if a half-width is not finite and > 0.
  PoseSensor(SensorBounds bounds, std::uint64_t seed);

  /// A box of half-widths (hx, hy, htheta), rounded outward, containing `truth`: its centre is
  /// truth + o with every |o_i| < h_i drawn uniformly.
  StateBox measure(const Eigen::Vector3d& truth);

  const SensorBounds& bounds() const noexcept { return bounds_; }

 private:
  SensorBounds bounds_;
  std::mt19937_64 engine_;
};

}  // namespace vtt::plant
