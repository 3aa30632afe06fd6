#pragma once
// A hand-made tube for the plant's tube-check tests (unit and process): a straight corridor up
// the line x = 1 from y = 0.5 to y = 9, from the reference start box (x, y in [0.9, 1.1],
// heading pi/2 +- 0.05): x within 0.25 m of the line, heading within 0.15 rad of pi/2 (the
// reference scenario's tracking margins), a box every 0.25 m.
#include <cstdint>

#include "core/plant/polyline_tube.hpp"

namespace vtt::plant_node::testing {

inline plant::PolylineTubeSpec corridor_spec() {
  plant::PolylineTubeSpec spec;
  spec.waypoints = {{1.0, 0.5}, {1.0, 9.0}};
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

}  // namespace vtt::plant_node::testing
