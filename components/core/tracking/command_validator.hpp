#pragma once
/// The safety verdict of the tracker: validated integration of the Dubins car under exactly the
/// control that will be applied, from a state enclosure, with every disturbance of the declared
/// bounds, checked step by step against the tube.
///
/// A step is accepted only if its whole-step (a priori) enclosure - which holds the state for
/// every t in the step, not only at the grid points - is proved inside the union of the given
/// window of tube boxes (tube_cover.hpp). One failing step rejects the segment.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/model/dubins_car.hpp"
#include "core/ode/validated_integrator.hpp"
#include "core/tracking/tube_cover.hpp"

namespace vtt::tracking {

/// A state box over a time interval.
struct TimedStateBox {
  Interval time;  ///< [s]
  StateBox box;
};

/// One constant-control piece. Commands may be intervals (a command whose value is uncertain to
/// the tracker, e.g. which of two commands is in force); a braked piece holds the pose exactly.
struct Segment {
  Interval v;               ///< commanded speed [m/s]
  Interval u;               ///< commanded turn rate [rad/s]
  double duration_s = 0.0;  ///< >= 0
  bool braked = false;      ///< no command in force: the plant holds its pose (dubins_plant.hpp)
};

struct ValidatorSettings {
  double speed_disturbance = 0.02;  ///< declared |d| bound (relative)
  double turn_disturbance = 0.02;   ///< declared |e| bound [rad/s]
  IntegratorSettings integrator = default_integrator_settings();
  CoverSettings cover;

  /// Fixed 20 ms steps, low orders: the enclosures over one control horizon are small, and the
  /// cost per cycle must stay far below the control period (see BENCHMARKS.md). Every parameter
  /// is declared time-varying: the plant redraws (d, e) at any instant, and an interval command
  /// means "any of these commands, switching at unknown instants".
  static IntegratorSettings default_integrator_settings();
};

/// Result of checking one segment.
struct SegmentCheck {
  bool ok = false;
  StateBox end;                      ///< enclosure at the segment's end (valid if ok)
  std::vector<TimedStateBox> steps;  ///< whole-step enclosures (absolute times)
  std::string reason;                ///< why it failed (empty if ok)
};

class CommandValidator {
 public:
  /// Throws std::invalid_argument for negative bounds or bad integrator settings.
  explicit CommandValidator(const ValidatorSettings& settings);

  /// Integrates from `start` at time t0_s under `segment` and checks every step against the
  /// tube boxes of `window`. `out` is overwritten (its storage reused).
  void check(const StateBox& start, double t0_s, const Segment& segment,
             std::span<const TubeBox> window, SegmentCheck& out);

  const ValidatorSettings& settings() const noexcept { return settings_; }

 private:
  ValidatorSettings settings_;
  DubinsCar car_;
  ValidatedIntegrator integrator_;
  IntegrationResult scratch_;
  IVector x0_;
};

}  // namespace vtt::tracking
