#pragma once
/// Edge enclosures by the project's general validated integrator (Taylor models, Picard a priori
/// enclosure; core/ode) on the DubinsCar model, with the actuation disturbances declared
/// time-varying (a differential inclusion, as the plant redraws them every few milliseconds).
/// An alternative to the closed-form DubinsInclusionPropagator: tighter for wide heading boxes,
/// dearer per edge; selected with the scenario's `planner.propagator: taylor_model`.
///
/// Not thread-safe (the integrator owns a workspace): one planner per thread.
#include <memory>

#include "core/ode/validated_integrator.hpp"
#include "core/planning/edge_propagator.hpp"
#include "core/scenario/scenario.hpp"

namespace vtt::planning {

class IntegratorEdgePropagator final : public EdgePropagator {
 public:
  /// `step_s` (> 0) is the planner's step: the integrator runs fixed steps of that length (it
  /// halves a step only when the a priori enclosure fails). Throws std::invalid_argument for bad
  /// bounds or settings.
  IntegratorEdgePropagator(ActuationDisturbance disturbance, double step_s, int taylor_order = 6,
                           int tm_order = 2);

  /// One integration over steps * step_s, then every step is visited in order (the integration
  /// itself cannot stop early). Steps after a failed integration step are not reported.
  int propagate(const StateBox& start, Control c, double step_s, int steps,
                const StepVisitor& visit) const override;
  Interval applied_speed(Control c) const override;

 private:
  ActuationDisturbance disturbance_;
  std::unique_ptr<ValidatedIntegrator> integrator_;  // mutable state behind a const interface
  std::unique_ptr<IntegrationResult> result_;        // reused storage
};

}  // namespace vtt::planning
