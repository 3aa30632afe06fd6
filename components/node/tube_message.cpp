#include "node/tube_message.hpp"

namespace vtt::node {
namespace {

msg::Interval wire(const Interval& i) { return {i.lower(), i.upper()}; }

msg::StateBox wire_state(const StateBox& b) { return {wire(b(0)), wire(b(1)), wire(b(2))}; }

msg::PlanarBox wire_planar(const PlanarBox& b) { return {wire(b(0)), wire(b(1))}; }

}  // namespace

msg::Tube tube_message(const Scenario& s, const Tube& tube, msg::Time stamp,
                       const std::string& frame_id) {
  msg::Tube m;
  m.header.stamp = stamp;
  m.header.frame_id = frame_id;
  m.plan_id = tube.plan_id;
  m.workspace = wire_planar(s.workspace);
  for (const PlanarBox& o : s.obstacles) m.obstacles.push_back(wire_planar(o));
  m.initial = wire_state(s.initial);
  m.goal = wire_state(s.goal);
  m.boxes.reserve(tube.boxes.size());
  for (const TubeBox& b : tube.boxes) {
    m.boxes.push_back({wire(b.time),
                       wire_state(b.state),
                       {wire(b.flat(0)), wire(b.flat(1)), wire(b.flat(2)), wire(b.flat(3))}});
  }
  return m;
}

}  // namespace vtt::node
