#pragma once
/// Validated enclosure of the Dubins car with TIME-VARYING bounded actuation disturbance (a
/// differential inclusion), in closed form; the planner's default edge propagator.
///
/// Why not the general ValidatedIntegrator: it encloses solutions for parameters that are
/// constant over one integration, while the plant redraws (d, e) every few milliseconds. For
///   x' = v (1 + d(t)) cos(theta),  y' = v (1 + d(t)) sin(theta),  theta' = u + e(t),
/// with |d(t)| <= dv, |e(t)| <= du measurable and (v, u) the constant command, one has, for t >= 0
/// from a state (x0, y0, theta0):
///   theta(t) = theta0 + u t + E(t),  |E(t)| <= du t,
///   x(t) = x0 + v t sinc(u t / 2) cos(theta0 + u t / 2) + R(t),  |R(t)| <= v (dv t + du t^2 / 2),
/// (same for y with sin), because v cos(theta) = v cos(theta_n) + v (cos theta - cos theta_n)
/// + v d cos(theta), |cos theta - cos theta_n| <= |E(s)| <= du s and |d cos theta| <= dv, with
/// theta_n(s) = theta0 + u s whose integral is the chord term. Evaluating these bounds in outward
/// rounded interval arithmetic over the start box and t in [0, h] (over the step) or t = h (end
/// of step) gives the two enclosures of a step; sinc is enclosed by its alternating series
///   1 - w^2/6 + w^4/120 - [0, 1] w^6/5040, valid for |w| <= 1 (terms decrease there).
/// Steps are chained from the previous end enclosure.
#include "core/planning/edge_propagator.hpp"
#include "core/scenario/scenario.hpp"

namespace vtt::planning {

class DubinsInclusionPropagator final : public EdgePropagator {
 public:
  /// dv, du >= 0 (throws std::invalid_argument).
  explicit DubinsInclusionPropagator(ActuationDisturbance disturbance);

  /// Preconditions (std::invalid_argument): step_s > 0, steps >= 1, |c.u| step_s <= 2,
  /// c.v >= 0. A start box that is empty or unbounded gives 0 steps.
  int propagate(const StateBox& start, Control c, double step_s, int steps,
                const StepVisitor& visit) const override;
  Interval applied_speed(Control c) const override;

  /// One step from `from` whose length lies in h (h > 0): the enclosure over [0, h] and at the
  /// end of the step.
  void step(const StateBox& from, Control c, const Interval& h, StateBox& over_step,
            StateBox& at_end) const;

 private:
  ActuationDisturbance disturbance_;
};

/// Enclosure of sin(w)/w over w (precondition: |w| <= 1).
Interval sinc_small(const Interval& w);

/// Enclosure of the exact undisturbed flow that dubins_nominal_flow approximates in doubles:
/// the state after t >= 0 seconds from x0 under the constant control c.
StateBox enclose_dubins_flow(const Eigen::Vector3d& x0, Control c, double t);

}  // namespace vtt::planning
