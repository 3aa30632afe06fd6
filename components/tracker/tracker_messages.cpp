#include "tracker/tracker_messages.hpp"

#include <cmath>
#include <stdexcept>

#include "node/wire_time.hpp"

namespace vtt::tracker_node {

namespace {

Interval interval(const msg::Interval& i, bool allow_infinite, const char* what) {
  const Interval r(i.lower, i.upper);
  const bool finite = std::isfinite(i.lower) && std::isfinite(i.upper);
  if (r.is_empty() || (!allow_infinite && !finite)) {
    throw std::invalid_argument(std::string(what) + ": invalid interval [" +
                                std::to_string(i.lower) + ", " + std::to_string(i.upper) + "]");
  }
  return r;
}

msg::Interval wire(const Interval& i) { return {i.lower(), i.upper()}; }

msg::Marker marker(const std::string& ns, std::int32_t type, std::int64_t stamp_ns,
                   const std::string& frame_id) {
  msg::Marker m;
  m.header = {node::time_from_ns(stamp_ns), frame_id};
  m.ns = ns;
  m.type = type;
  m.action = msg::Marker::kAdd;
  m.pose.orientation.w = 1.0;
  return m;
}

}  // namespace

StateBox box_from_message(const msg::StateBox& b) {
  StateBox s;
  s << interval(b.x, false, "x"), interval(b.y, false, "y"), interval(b.theta, true, "theta");
  return s;
}

Tube tube_from_message(const msg::Tube& m) {
  if (m.boxes.empty()) throw std::invalid_argument("tube message has no boxes");
  Tube t;
  t.plan_id = m.plan_id;
  t.boxes.reserve(m.boxes.size());
  for (std::size_t k = 0; k < m.boxes.size(); ++k) {
    const msg::TubeBox& b = m.boxes[k];
    try {
      TubeBox tb;
      tb.time = interval(b.time, false, "time");
      tb.state = box_from_message(b.state);
      tb.flat << interval(b.flat.z1, false, "z1"), interval(b.flat.z2, false, "z2"),
          interval(b.flat.dz1, false, "dz1"), interval(b.flat.dz2, false, "dz2");
      t.boxes.push_back(tb);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("tube box " + std::to_string(k) + ": " + e.what());
    }
  }
  return t;
}

StateBox goal_from_message(const msg::Tube& m) {
  StateBox g;
  g << interval(m.goal.x, false, "goal x"), interval(m.goal.y, false, "goal y"),
      interval(m.goal.theta, true, "goal theta");
  return g;
}

msg::Command command_message(const tracking::TrackerCommand& c, std::int64_t start_ns,
                             std::int64_t stamp_ns, std::uint64_t plan_id,
                             const std::string& frame_id) {
  msg::Command m;
  m.header = {node::time_from_ns(stamp_ns), frame_id};
  m.seq = c.seq;
  m.plan_id = plan_id;
  m.v = c.v;
  m.u = c.u;
  m.start = node::time_from_ns(start_ns);
  m.horizon = node::duration_from_ns(c.horizon_ns);  // validated up to at least this
  m.target_box = static_cast<std::uint32_t>(c.target_box);
  m.enclosure.reserve(c.enclosure.size());
  for (const tracking::TimedStateBox& s : c.enclosure) {
    m.enclosure.push_back({wire(s.time), {wire(s.box(0)), wire(s.box(1)), wire(s.box(2))}});
  }
  return m;
}

namespace {

void add_outline(msg::Marker& m, const StateBox& b) {
  const double x0 = b(0).lower(), x1 = b(0).upper();
  const double y0 = b(1).lower(), y1 = b(1).upper();
  const msg::Point c[4] = {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
  for (int e = 0; e < 4; ++e) {
    m.points.push_back(c[e]);
    m.points.push_back(c[(e + 1) % 4]);
  }
}

}  // namespace

msg::MarkerArray tracker_markers(const tracking::CycleReport& report, const StateBox& pose,
                                 const tracking::Tracker& tracker, std::int64_t stamp_ns,
                                 const std::string& frame_id) {
  // config/rviz/README.md: DELETEALL first, then namespaces pose_enclosure, reference,
  // horizon_enclosure (and spline: the whole Hermite spline).
  msg::MarkerArray a;
  msg::Marker clear = marker("", 0, stamp_ns, frame_id);
  clear.action = msg::Marker::kDeleteall;
  a.markers.push_back(clear);
  msg::Marker box = marker("pose_enclosure", msg::Marker::kLineList, stamp_ns, frame_id);
  box.scale.x = 0.005;
  box.color = {0.0F, 0.8F, 0.0F, 1.0F};
  add_outline(box, pose);
  a.markers.push_back(std::move(box));
  // Only a cycle that tried a moving command has a reference point (no dot at the origin).
  if (report.reference) {
    msg::Marker ref = marker("reference", msg::Marker::kSphereList, stamp_ns, frame_id);
    ref.scale = {0.04, 0.04, 0.04};
    ref.color = {1.0F, 0.0F, 0.0F, 1.0F};
    ref.points.push_back({report.reference->z[0], report.reference->z[1], 0.0});
    a.markers.push_back(std::move(ref));
  }
  if (tracker.spline()) {
    msg::Marker line = marker("spline", msg::Marker::kLineStrip, stamp_ns, frame_id);
    line.scale.x = 0.01;
    line.color = {1.0F, 0.5F, 0.0F, 1.0F};
    const tracking::HermiteSpline& s = tracker.spline()->spline;
    for (int k = 0; k <= 20; ++k) {
      const tracking::FlatReference r = s.at(s.duration() * k / 20.0);
      line.points.push_back({r.z[0], r.z[1], 0.0});
    }
    a.markers.push_back(std::move(line));
  }
  if (report.command) {
    msg::Marker boxes = marker("horizon_enclosure", msg::Marker::kLineList, stamp_ns, frame_id);
    boxes.scale.x = 0.005;
    boxes.color = {0.0F, 0.6F, 1.0F, 1.0F};
    for (const tracking::TimedStateBox& s : report.command->enclosure) add_outline(boxes, s.box);
    a.markers.push_back(std::move(boxes));
  }
  return a;
}

}  // namespace vtt::tracker_node
