#include "core/planning/dubins_inclusion_propagator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vtt::planning {

Interval sinc_small(const Interval& w) {
  const Interval w2 = sqr(w);
  const Interval w4 = sqr(w2);
  const Interval w6 = w4 * w2;
  return 1.0 - w2 / 6.0 + w4 / 120.0 - Interval(0.0, 1.0) * (w6 / 5040.0);
}

StateBox enclose_dubins_flow(const Eigen::Vector3d& x0, Control c, double t) {
  const Interval w = Interval(c.u) * Interval(t) / 2.0;
  // sin(w) / w is tight (a few ulps) whenever 0 is not in w; w holds 0 only for u t = 0 (or an
  // underflow), where the series is as tight.
  const Interval sinc = w.contains(0.0) ? sinc_small(w) : sin(w) / w;
  const Interval chord = Interval(c.v) * Interval(t) * sinc;
  const Interval mid_heading = Interval(x0(2)) + w;
  StateBox b;
  b << Interval(x0(0)) + chord * cos(mid_heading), Interval(x0(1)) + chord * sin(mid_heading),
      Interval(x0(2)) + Interval(c.u) * Interval(t);
  return b;
}

DubinsInclusionPropagator::DubinsInclusionPropagator(ActuationDisturbance disturbance)
    : disturbance_(disturbance) {
  disturbance.check("DubinsInclusionPropagator");
}

Interval DubinsInclusionPropagator::applied_speed(Control c) const {
  return Interval(c.v) * (1.0 + Interval(-disturbance_.dv, disturbance_.dv));
}

void DubinsInclusionPropagator::step(const StateBox& from, Control c, const Interval& h,
                                     StateBox& over_step, StateBox& at_end) const {
  const Interval v(c.v), u(c.u), dv(disturbance_.dv), du(disturbance_.du);
  const Interval unit(-1.0, 1.0);
  // Remainder bound at the end of the step; it increases with t, so it also bounds [0, h].
  const Interval hh(h.upper());
  const Interval r = v * (dv * hh + du * sqr(hh) / 2.0);
  const Interval heading_rate = u + du * unit;
  auto enclose = [&](const Interval& t, StateBox& out) {
    const Interval w = u * t / 2.0;
    const Interval chord = v * t * sinc_small(w);
    const Interval mid_heading = from(2) + w;
    out(0) = from(0) + chord * cos(mid_heading) + r * unit;
    out(1) = from(1) + chord * sin(mid_heading) + r * unit;
    out(2) = from(2) + heading_rate * t;
  };
  enclose(Interval(0.0, h.upper()), over_step);
  enclose(h, at_end);
  // at_end is mathematically inside over_step; intersecting keeps that true after rounding.
  at_end = intersect(at_end, over_step);
}

int DubinsInclusionPropagator::propagate(const StateBox& start, Control c, double step_s, int steps,
                                         const StepVisitor& visit) const {
  if (!(step_s > 0) || steps < 1 || !(c.v >= 0) || !(std::fabs(c.u) * step_s <= 2.0)) {
    throw std::invalid_argument(
        "DubinsInclusionPropagator: need step_s > 0, steps >= 1, v >= 0, "
        "|u| step_s <= 2; got step_s=" +
        std::to_string(step_s) + " steps=" + std::to_string(steps) + " v=" + std::to_string(c.v) +
        " u=" + std::to_string(c.u));
  }
  for (int i = 0; i < 3; ++i) {
    if (start(i).is_empty() || !start(i).is_bounded()) return 0;
  }
  StepEnclosure s;
  StateBox from = start;
  for (int k = 0; k < steps; ++k) {
    s.t0 = k * step_s;
    s.t1 = (k + 1) * step_s;
    // The step length as an interval, so that the enclosures hold for the exact t1 - t0 even
    // when the subtraction rounds (it does not for the dyadic steps the planner uses).
    const Interval h(rounding::sub_down(s.t1, s.t0), rounding::sub_up(s.t1, s.t0));
    step(from, c, h, s.over_step, s.at_end);
    if (!visit(s)) return k;
    from = s.at_end;
  }
  return steps;
}

}  // namespace vtt::planning
