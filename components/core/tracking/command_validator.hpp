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

#include "core/model/actuation_disturbance.hpp"
#include "core/model/dubins_car.hpp"
#include "core/model/stop_model.hpp"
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
/// Its duration is an enclosure (seconds_of_ns of exact nanoseconds, core/interval/duration.hpp):
/// the checked steps cover up to its upper end, the end enclosure holds the state at every
/// duration in it.
struct Segment {
  Interval v;                         ///< commanded speed [m/s]
  Interval u;                         ///< commanded turn rate [rad/s]
  Interval duration = Interval(0.0);  ///< [s], >= 0
  bool braked = false;                ///< the plant holds its pose (core/model/stop_model.hpp)

  /// The piece under the command(s) (v, u): braked exactly when every one of them is the stop
  /// command, as the plant does (stop_model.hpp).
  static Segment command(const Interval& v, const Interval& u, const Interval& duration) {
    return {v, u, duration, holds_pose(v, u)};
  }
  /// No command in force: braked.
  static Segment brake(const Interval& duration) {
    return {Interval(0.0), Interval(0.0), duration, true};
  }
};

struct ValidatorSettings {
  ActuationDisturbance disturbance;  ///< the declared bounds the proof assumes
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

  /// Integrates from `start` under `segment` and checks every step against the tube boxes of
  /// `window`; step times are relative to the segment's start. `out` is overwritten (its storage
  /// reused).
  void check(const StateBox& start, const Segment& segment, std::span<const TubeBox> window,
             SegmentCheck& out);

  /// The enclosure at the end of `segment` from `start`, without any tube check (the tracker's
  /// model monitor). False if the integration fails (`end` is then unspecified).
  bool enclose(const StateBox& start, const Segment& segment, StateBox& end);

  const ValidatorSettings& settings() const noexcept { return settings_; }

 private:
  /// Validated integration of a moving segment into scratch_; false if it failed.
  bool integrate(const StateBox& start, const Segment& segment);
  /// The enclosure at every duration in segment.duration after integrate() succeeded.
  StateBox end_box(const Segment& segment) const;

  ValidatorSettings settings_;
  DubinsCar car_;
  ValidatedIntegrator integrator_;
  IntegrationResult scratch_;
  IVector x0_;
  IVector p_;
};

}  // namespace vtt::tracking
