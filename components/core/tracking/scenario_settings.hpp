#pragma once
/// The parts of the tracker's settings that belong to the scenario, not to the tracker's tuning:
/// actuation bounds and declared disturbance bounds.
#include "core/scenario/scenario.hpp"
#include "core/tracking/tracker_settings.hpp"

namespace vtt::tracking {

/// Sets feedback.min_speed = v_min (the slowest moving command; stopping is the separate stop
/// command), feedback.max_speed = v_max, feedback.max_turn_rate = min(-u_min, u_max) (the law
/// clamps symmetrically), and the validator's disturbance bounds. Throws std::invalid_argument
/// if the bounds do not allow a moving command (v_min <= 0 or u bounds not around 0).
void apply_scenario(const Scenario& scenario, TrackerSettings& settings);

}  // namespace vtt::tracking
