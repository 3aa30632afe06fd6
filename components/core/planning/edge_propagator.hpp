#pragma once
/// What the box-RRT needs from validated integration: the enclosures of one tree edge, step by
/// step. Implementations wrap a validated integrator (DubinsEdgePropagator) or, in tests, an
/// independent enclosure; the planner never integrates itself.
#include <Eigen/Core>
#include <functional>

#include "core/tube/tube.hpp"

namespace vtt::planning {

/// A commanded control of the Dubins car, held constant over an edge: v [m/s], u [rad/s].
struct Control {
  double v = 0;
  double u = 0;
  friend bool operator==(const Control&, const Control&) = default;
};

/// The validated result of one integration step [t0, t1] (seconds from the edge's start).
struct StepEnclosure {
  double t0 = 0;
  double t1 = 0;
  /// Contains x(t) for every t in [t0, t1], every start state and every admissible disturbance.
  StateBox over_step;
  /// Contains x(t1) for the same; a subset of over_step.
  StateBox at_end;
};

class EdgePropagator {
 public:
  /// Called after each step; returning false stops the integration (e.g. the step is in
  /// collision, or the goal was reached).
  using StepVisitor = std::function<bool(const StepEnclosure&)>;

  virtual ~EdgePropagator() = default;

  /// Integrates every trajectory starting in `start` (bounded, non-empty) under the commanded
  /// control `c` and every admissible actuation disturbance, in `steps` (>= 1) steps of `step_s`
  /// (> 0) seconds, calling `visit` after each step. Returns the number of steps completed and
  /// visited; fewer than `steps` when `visit` stopped it or the integrator could not enclose a
  /// step (then no enclosure is reported for that step).
  virtual int propagate(const StateBox& start, Control c, double step_s, int steps,
                        const StepVisitor& visit) const = 0;

  /// Enclosure of the applied speed v_cmd (1 + d), |d| <= dv, for the flat-output derivative
  /// z' = v (cos theta, sin theta).
  virtual Interval applied_speed(Control c) const = 0;
};

/// The undisturbed Dubins flow of a point under constant (v, u) for t seconds, in doubles
/// (not validated: it only places nominal states, which the planner then encloses in boxes).
Eigen::Vector3d dubins_nominal_flow(const Eigen::Vector3d& x0, Control c, double t);

}  // namespace vtt::planning
