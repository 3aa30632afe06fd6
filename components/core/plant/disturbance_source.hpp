#pragma once
/// The actuation disturbance of the simulated plant: applied v = v_cmd (1 + d), applied
/// u = u_cmd + e (DubinsCar's model), with (d, e) held constant over a switching period and then
/// redrawn. Seeded, so a run is reproducible.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <random>

namespace vtt::plant {

/// Bounds |d| <= dv (relative, on the speed) and |e| <= du [rad/s] (absolute, on the turn rate).
struct DisturbanceBounds {
  double dv = 0.02;
  double du = 0.02;
};

/// How (d, e) is chosen at each switch.
enum class DisturbanceMode {
  kNone,         ///< d = e = 0
  kUniform,      ///< uniform in the bounds
  kBangBang,     ///< a random corner of the bounds (|d| = dv, |e| = du): always at the bounds
  kAdversarial,  ///< the corner that maximises the adversary's score after one switching period
};

/// (d, e) pair.
struct Disturbance {
  double d = 0.0;
  double e = 0.0;
};

class DisturbanceSource {
 public:
  /// Scores a state (larger = worse for the controller, e.g. minus the distance to the tube's
  /// boundary). Used by kAdversarial; must be set for that mode.
  using Adversary = std::function<double(const Eigen::Vector3d& state)>;

  /// bounds >= 0 (they may exceed the tracker's declared bounds: negative tests do that);
  /// switch_period_s > 0. Throws std::invalid_argument on bad values.
  DisturbanceSource(DisturbanceBounds bounds, DisturbanceMode mode, std::uint64_t seed,
                    double switch_period_s = 0.005);

  void set_adversary(Adversary adversary) { adversary_ = std::move(adversary); }

  /// The disturbance for the next switching period, for a robot in `state` under the command
  /// (v_cmd, u_cmd). Throws std::logic_error in kAdversarial mode without an adversary.
  Disturbance draw(const Eigen::Vector3d& state, double v_cmd, double u_cmd);

  double switch_period() const noexcept { return switch_period_; }
  const DisturbanceBounds& bounds() const noexcept { return bounds_; }
  DisturbanceMode mode() const noexcept { return mode_; }

 private:
  double uniform(double lo, double hi);

  DisturbanceBounds bounds_;
  DisturbanceMode mode_;
  double switch_period_;
  std::mt19937_64 engine_;
  Adversary adversary_;
};

}  // namespace vtt::plant
