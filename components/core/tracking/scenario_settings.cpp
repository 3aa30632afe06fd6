#include "core/tracking/scenario_settings.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace vtt::tracking {

void apply_scenario(const Scenario& scenario, TrackerSettings& settings) {
  const ControlBounds& c = scenario.controls;
  if (!(c.v_min > 0.0) || !(c.v_max >= c.v_min) || !(c.u_min < 0.0) || !(c.u_max > 0.0)) {
    std::ostringstream os;
    os << "tracker: scenario '" << scenario.name << "' control bounds v [" << c.v_min << ", "
       << c.v_max << "], u [" << c.u_min << ", " << c.u_max
       << "] need 0 < v_min <= v_max and u_min < 0 < u_max";
    throw std::invalid_argument(os.str());
  }
  settings.feedback.min_speed = c.v_min;
  settings.feedback.max_speed = c.v_max;
  settings.feedback.max_turn_rate = std::min(-c.u_min, c.u_max);
  // Any command the plant accepts (the stop, or v in [v_min, v_max]) may be an unknown one.
  settings.unknown_speed = Interval(0.0, c.v_max);
  settings.unknown_turn_rate = Interval(c.u_min, c.u_max);
  settings.validator.disturbance = scenario.disturbance;
}

}  // namespace vtt::tracking
