#include "core/tracking/command_validator.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vtt::tracking {

namespace {

const ValidatorSettings& checked(const ValidatorSettings& s) {
  s.disturbance.check("validator");
  if (s.cover.max_pieces < 1) {
    throw std::invalid_argument("validator: cover.max_pieces must be >= 1, got " +
                                std::to_string(s.cover.max_pieces));
  }
  return s;
}

StateBox to_state(const IVector& v) {
  StateBox b;
  b << v(0), v(1), v(2);
  return b;
}

}  // namespace

IntegratorSettings ValidatorSettings::default_integrator_settings() {
  IntegratorSettings s;
  s.taylor_order = 5;
  s.tm_order = 2;
  s.fixed_step = 0.02;
  s.min_step = 1e-4;
  s.max_steps = 1000;
  // The plant may redraw (d, e) at any instant inside their bounds, so the check must hold for
  // every bounded time-varying disturbance, not only for constant ones (a differential
  // inclusion): a switching turn-rate error escapes constant-parameter enclosures
  // (tests/unit/core/ode/integrator_inclusion_soundness_test.cpp).
  // The commanded speed and turn rate too: a Segment with interval commands stands for "one of
  // these commands, switching at unknown instants" (Tracker's uncertain prefix); for a point
  // command this is the same as constant.
  s.time_varying_parameters = {DubinsCar::kSpeed, DubinsCar::kTurnRate,
                               DubinsCar::kSpeedDisturbance, DubinsCar::kTurnDisturbance};
  return s;
}

CommandValidator::CommandValidator(const ValidatorSettings& settings)
    : settings_(checked(settings)),
      integrator_(car_, settings.integrator),
      x0_(3),
      p_(DubinsCar::kParamDim) {}

bool CommandValidator::integrate(const StateBox& start, const Segment& segment) {
  x0_ << start(0), start(1), start(2);
  p_ = DubinsCar::parameter_box(segment.v, segment.u, settings_.disturbance.dv,
                                settings_.disturbance.du);
  integrator_.integrate(x0_, p_, 0.0, segment.duration.upper(), scratch_);
  return scratch_.ok();
}

StateBox CommandValidator::end_box(const Segment& segment) const {
  StateBox at_upper = to_state(scratch_.final_box());
  const double lo = segment.duration.lower();
  const IntegrationStep& last = scratch_.steps.back();
  if (lo == segment.duration.upper()) return at_upper;
  if (!(last.time.lower() <= lo)) {
    // The last step is shorter than the duration's width (never with the merge rule of the
    // integrator's last step, but then sound anyway): the hull of every step that may hold d.
    StateBox end = at_upper;
    for (const IntegrationStep& s : scratch_.steps) {
      if (s.time.upper() >= lo) end = hull(end, to_state(s.over_step));
    }
    return end;
  }
  // The duration is only known to lie in [lo, hi]: x(d) = x(hi) - integral_d^hi f, and the last
  // whole-step box holds x over [d, hi], so x(d) is in x(hi) - [0, hi - lo] f(that box), and in
  // that box itself.
  const StateBox over = to_state(last.over_step);
  std::array<Interval, 3> f{};
  car_.rhs_impl<Interval>(std::span<const Interval>(over.data(), 3),
                          std::span<const Interval>(p_.data(), DubinsCar::kParamDim),
                          std::span<Interval>(f));
  const Interval back =
      Interval(0.0) - (Interval(segment.duration.upper()) - Interval(lo)) * Interval(0.0, 1.0);
  StateBox end;
  for (int i = 0; i < 3; ++i) {
    end(i) = intersect(at_upper(i) + back * f[static_cast<std::size_t>(i)], over(i));
  }
  return end;
}

void CommandValidator::check(const StateBox& start, const Segment& segment,
                             std::span<const TubeBox> window, SegmentCheck& out) {
  out.ok = false;
  out.steps.clear();
  out.reason.clear();
  if (segment.braked || segment.duration.upper() == 0.0) {
    // A braked car holds its pose exactly: the start box is the enclosure over the segment.
    out.steps.push_back({Interval(0.0, segment.duration.upper()), start});
    out.end = start;
    if (!covered_by(start, window, settings_.cover)) {
      out.reason = "braked pose not inside the tube";
      return;
    }
    out.ok = true;
    return;
  }
  if (!integrate(start, segment)) {
    out.reason = std::string("integration failed: ") + scratch_.failure;
    return;
  }
  for (const IntegrationStep& s : scratch_.steps) {
    const StateBox b = to_state(s.over_step);
    out.steps.push_back({s.time, b});
    if (!covered_by(b, window, settings_.cover)) {
      std::ostringstream os;
      os << "step [" << s.time.lower() << ", " << s.time.upper() << "] s leaves the tube";
      out.reason = os.str();
      return;
    }
  }
  out.end = end_box(segment);
  out.ok = true;
}

bool CommandValidator::enclose(const StateBox& start, const Segment& segment, StateBox& end) {
  if (segment.braked || segment.duration.upper() == 0.0) {
    end = start;
    return true;
  }
  if (!integrate(start, segment)) return false;
  end = end_box(segment);
  return true;
}

}  // namespace vtt::tracking
