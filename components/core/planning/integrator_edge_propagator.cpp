#include "core/planning/integrator_edge_propagator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/model/dubins_car.hpp"

namespace vtt::planning {

namespace {

IntegratorSettings settings_for(double step_s, int taylor_order, int tm_order) {
  if (!(step_s > 0)) {
    throw std::invalid_argument("IntegratorEdgePropagator: step_s must be > 0, got " +
                                std::to_string(step_s));
  }
  IntegratorSettings s;
  s.taylor_order = taylor_order;
  s.tm_order = tm_order;
  s.fixed_step = step_s;
  s.max_step = step_s;
  s.time_varying_parameters = {DubinsCar::kSpeedDisturbance, DubinsCar::kTurnDisturbance};
  return s;
}

}  // namespace

IntegratorEdgePropagator::IntegratorEdgePropagator(ActuationDisturbance disturbance, double step_s,
                                                   int taylor_order, int tm_order)
    : disturbance_(disturbance),
      integrator_(std::make_unique<ValidatedIntegrator>(
          DubinsCar(), settings_for(step_s, taylor_order, tm_order))),
      result_(std::make_unique<IntegrationResult>()) {
  disturbance.check("IntegratorEdgePropagator");
}

Interval IntegratorEdgePropagator::applied_speed(Control c) const {
  return Interval(c.v) * (1.0 + Interval(-disturbance_.dv, disturbance_.dv));
}

int IntegratorEdgePropagator::propagate(const StateBox& start, Control c, double step_s, int steps,
                                        const StepVisitor& visit) const {
  if (!(step_s > 0) || steps < 1) {
    throw std::invalid_argument("IntegratorEdgePropagator: need step_s > 0 and steps >= 1");
  }
  IVector x0(3);
  x0 << start(0), start(1), start(2);
  const IVector p =
      DubinsCar::parameter_box(Interval(c.v), Interval(c.u), disturbance_.dv, disturbance_.du);
  integrator_->integrate(x0, p, 0.0, steps * step_s, *result_);
  int visited = 0;
  StepEnclosure s;
  for (const IntegrationStep& step : result_->steps) {
    s.t0 = step.time.lower();
    s.t1 = step.time.upper();
    s.over_step << step.over_step(0), step.over_step(1), step.over_step(2);
    s.at_end << step.at_end(0), step.at_end(1), step.at_end(2);
    if (!visit(s)) break;
    ++visited;
  }
  return visited;
}

}  // namespace vtt::planning
