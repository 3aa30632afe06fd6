#pragma once
// A hand-made tube for the plant's tube-check tests (unit and process): a straight corridor up
// the line x = 1 from y = 1 to y = 9, from the reference start box (x, y in [0.9, 1.1],
// heading pi/2 +- 0.05, inside its first box): x within 0.25 m of the line, heading within
// 0.15 rad of pi/2 (the reference scenario's tracking margins), a box every 0.25 m.
#include <cstdint>
#include <numbers>

#include "core/plant/polyline_tube.hpp"
#include "node/tube_message.hpp"
#include "node/wire_time.hpp"

namespace vtt::plant_node::testing {

inline plant::PolylineTubeSpec corridor_spec() {
  plant::PolylineTubeSpec spec;
  spec.waypoints = {{1.0, 1.0}, {1.0, 9.0}};
  spec.half_width_m = 0.25;
  spec.half_length_m = 0.2;
  spec.spacing_m = 0.25;
  spec.heading_margin_rad = 0.15;
  spec.speed_m_s = 0.6;
  return spec;
}

inline Tube corridor(std::uint64_t plan_id) {
  Tube t = plant::make_polyline_tube(corridor_spec());
  t.plan_id = plan_id;
  return t;
}

/// The tube message of `tube` as the planner sends it (frame "map"), its start the reference
/// start box.
inline msg::Tube corridor_message(const Tube& tube, std::int64_t stamp_ns) {
  Scenario scenario;
  scenario.name = "corridor";
  constexpr double kHalfPi = std::numbers::pi / 2;
  scenario.initial =
      StateBox(Interval(0.9, 1.1), Interval(0.9, 1.1), Interval(kHalfPi - 0.05, kHalfPi + 0.05));
  return node::tube_message(scenario, tube, node::time_from_ns(stamp_ns), "map");
}

}  // namespace vtt::plant_node::testing
