#pragma once
/// The plant's pose sensor: a box guaranteed to contain the true state, not centred on it
/// (the box is offset randomly inside the sensor bounds, as a real localisation would be).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>
#include <string_view>

#include "core/tube/tube.hpp"

namespace vtt::plant {

/// Half-widths of the pose enclosure: x [m], y [m], theta [rad]; all > 0.
struct SensorBounds {
  double hx = 0.02;
  double hy = 0.02;
  double htheta = 0.01;
};

/// Where the truth lies in the pose box.
enum class SensorMode {
  kUniform,  ///< the box's centre is truth + o, every |o_i| < h_i drawn uniformly
  /// The truth exactly on a corner of the box, the corner drawn at random each time: the worst
  /// case for the proof (the enclosure holds the truth with no room to spare).
  kCorner,
};

/// The parameter spelling: "uniform", "corner".
std::string_view to_string(SensorMode mode);
/// The mode spelt `name` (as to_string), or none.
std::optional<SensorMode> sensor_mode_named(std::string_view name);

class PoseSensor {
 public:
  /// Throws std::invalid_argument if a half-width is not finite and > 0.
  PoseSensor(SensorBounds bounds, std::uint64_t seed, SensorMode mode = SensorMode::kUniform);

  /// A box of half-widths (hx, hy, htheta), rounded outward, containing `truth` (lo <= truth <=
  /// hi exactly): offset uniformly (kUniform) or with `truth` a bound of every component
  /// (kCorner).
  StateBox measure(const Eigen::Vector3d& truth);
  /// The same for a truth in long double (DubinsPlant::true_state()): in corner mode its
  /// bounds are the doubles next to the truth on the outside (the truth is within one ulp of the
  /// corner, never outside the box).
  StateBox measure(const Eigen::Matrix<long double, 3, 1>& truth);

  const SensorBounds& bounds() const noexcept { return bounds_; }
  SensorMode mode() const noexcept { return mode_; }

 private:
  SensorBounds bounds_;
  SensorMode mode_;
  std::mt19937_64 engine_;
};

}  // namespace vtt::plant
