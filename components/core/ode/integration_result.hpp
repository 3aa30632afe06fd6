#pragma once
// Result types of the validated integrator (core/ode/validated_integrator.hpp).
#include <limits>
#include <string>
#include <vector>

#include "core/interval/box.hpp"
#include "core/interval/interval.hpp"

namespace vtt {

/// Outcome of one integration. Anything but kSuccess is an expected result, not an error.
enum class IntegrationStatus {
  kSuccess,       ///< validated from t0 to t_end
  kStepFailed,    ///< no a priori enclosure found even at min_step (e.g. blow-up)
  kTooManySteps,  ///< max_steps reached before t_end
  kInvalidInput,  ///< initial or parameter box empty, unbounded or NaN
};

/// Printable name of a status ("success", "step_failed", ...).
const char* to_string(IntegrationStatus status);

/// One validated step: for every initial state in the initial box and every parameter vector
/// in the parameter box, the solution exists on `time` and satisfies
///   x(t) in over_step  for all t in time,   x(time.upper()) in at_end.
struct IntegrationStep {
  Interval time;      ///< [t_k, t_{k+1}] [s], bounds exactly the step's start and end times
  IVector over_step;  ///< enclosure over the whole step (a priori, tightened by the series)
  IVector at_end;     ///< enclosure at t_{k+1} (Taylor-model range bound)
};

/// All steps from t0 up to t_end (or up to the failure).
struct IntegrationResult {
  IntegrationStatus status = IntegrationStatus::kSuccess;
  /// Consecutive steps: steps[0].time.lower() == t0, steps[i].time.upper() ==
  /// steps[i + 1].time.lower(); on success steps.back().time.upper() == t_end.
  std::vector<IntegrationStep> steps;
  /// Empty on success; otherwise what failed, with the time, the step size and the box.
  std::string failure;
  /// On failure: start time [s] of the step that could not be validated, the last step size
  /// tried [s], and the enclosure at that time. NaN / empty on success.
  double failed_at = std::numeric_limits<double>::quiet_NaN();
  double failed_step = std::numeric_limits<double>::quiet_NaN();
  IVector failed_box;

  bool ok() const { return status == IntegrationStatus::kSuccess; }
  /// Time reached by the validated steps (t0 if there are none).
  double reached_time() const { return steps.empty() ? start_time : steps.back().time.upper(); }
  /// Enclosure at reached_time() (the initial box if there are no steps).
  const IVector& final_box() const { return steps.empty() ? initial_box : steps.back().at_end; }
  /// Hull of over_step over all steps (the whole tube in one box; the initial box if none).
  IVector tube_hull() const;
  /// Enclosure of x(t) for all t in `time`: the hull of over_step of the steps that meet it.
  /// Where `time` is not inside [start_time, reached_time()] the result is the entire box
  /// (nothing is known there), never an empty one, so that inclusion checks cannot pass
  /// vacuously. A point time on a step boundary uses both steps' over_step boxes.
  IVector enclosure_over(const Interval& time) const;

  double start_time = 0.0;  ///< t0 [s]
  IVector initial_box;      ///< the initial box as given
};

}  // namespace vtt
