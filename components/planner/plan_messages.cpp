#include "planner/plan_messages.hpp"

#include <cstdio>

#include "node/planner_interface.hpp"

namespace vtt::planner_node {

namespace {

msg::Marker base_marker(const std::string& ns, std::int32_t id, std::int32_t type, msg::Time stamp,
                        const std::string& frame_id) {
  msg::Marker m;
  m.header.stamp = stamp;
  m.header.frame_id = frame_id;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = msg::Marker::kAdd;
  m.pose.orientation.w = 1.0;
  return m;
}

// The four edges of a rectangle as line-list point pairs.
void add_outline(msg::Marker& m, const Interval& x, const Interval& y) {
  const double x0 = x.lower(), x1 = x.upper(), y0 = y.lower(), y1 = y.upper();
  const msg::Point corners[4] = {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
  for (int i = 0; i < 4; ++i) {
    m.points.push_back(corners[i]);
    m.points.push_back(corners[(i + 1) % 4]);
  }
}

msg::Marker cube(const std::string& ns, std::int32_t id, const PlanarBox& b, msg::ColorRGBA c,
                 msg::Time stamp, const std::string& frame_id) {
  msg::Marker m = base_marker(ns, id, msg::Marker::kCube, stamp, frame_id);
  m.pose.position = {b(0).mid(), b(1).mid(), 0.0};
  m.scale = {b(0).width(), b(1).width(), 0.05};
  m.color = c;
  return m;
}

msg::Marker outline(const std::string& ns, const Interval& x, const Interval& y, msg::ColorRGBA c,
                    double line_m, msg::Time stamp, const std::string& frame_id) {
  msg::Marker m = base_marker(ns, 0, msg::Marker::kLineList, stamp, frame_id);
  add_outline(m, x, y);
  m.scale.x = line_m;
  m.color = c;
  return m;
}

std::string text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

msg::MarkerArray scene_markers(const Scenario& s, const Tube& tube, msg::Time stamp,
                               const std::string& frame_id) {
  msg::MarkerArray a;
  msg::Marker clear = base_marker("", 0, 0, stamp, frame_id);
  clear.action = msg::Marker::kDeleteall;
  a.markers.push_back(clear);
  a.markers.push_back(outline("workspace", s.workspace(0), s.workspace(1), {0.5F, 0.5F, 0.5F, 1.0F},
                              0.03, stamp, frame_id));
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    a.markers.push_back(cube("obstacles", static_cast<std::int32_t>(i), s.obstacles[i],
                             {0.85F, 0.1F, 0.1F, 1.0F}, stamp, frame_id));
  }
  a.markers.push_back(
      cube("goal", 0, PlanarBox(s.goal.head<2>()), {0.1F, 0.25F, 0.9F, 0.4F}, stamp, frame_id));
  a.markers.push_back(outline("initial", s.initial(0), s.initial(1), {0.5F, 0.5F, 0.5F, 1.0F}, 0.02,
                              stamp, frame_id));
  if (tube.boxes.empty()) return a;
  msg::Marker boxes = base_marker("tube", 0, msg::Marker::kLineList, stamp, frame_id);
  msg::Marker centres = base_marker("tube_centres", 0, msg::Marker::kSphereList, stamp, frame_id);
  boxes.scale.x = 0.015;
  boxes.color = {0.0F, 0.0F, 0.0F, 1.0F};
  centres.scale = {0.08, 0.08, 0.08};
  centres.color = {0.0F, 0.65F, 0.0F, 1.0F};
  for (const TubeBox& b : tube.boxes) {
    add_outline(boxes, b.state(0), b.state(1));
    centres.points.push_back({b.state(0).mid(), b.state(1).mid(), 0.0});
  }
  a.markers.push_back(std::move(boxes));
  a.markers.push_back(std::move(centres));
  return a;
}

msg::DiagnosticArray status_message(const std::string& node_name, const std::string& state,
                                    const planning::PlannerProgress& progress, std::size_t boxes,
                                    std::uint64_t plan_id, double plan_ms,
                                    const std::string& message, msg::Time stamp) {
  msg::DiagnosticStatus st;
  st.name = node_name;
  st.hardware_id = "vtt";
  st.level = state == "solved" || state == "waiting for a goal" ? msg::DiagnosticStatus::kOk
             : state == "planning" || state == "goal refused"   ? msg::DiagnosticStatus::kWarn
                                                                : msg::DiagnosticStatus::kError;
  st.message = state == "solved" ? "tube published" : state;
  using namespace status_key;
  st.values = {{std::string(kState), state},
               {std::string(kIterations), std::to_string(progress.iterations)},
               {std::string(kTreeSize), std::to_string(progress.tree_size)},
               {std::string(kBestDistance), text(progress.best_distance_to_goal)},
               {std::string(kBoxes), std::to_string(boxes)},
               {std::string(kPlanId), std::to_string(plan_id)},
               {std::string(kPlanMs), text(plan_ms)},
               {std::string(kMessage), message}};
  msg::DiagnosticArray a;
  a.header.stamp = stamp;
  a.status.push_back(std::move(st));
  return a;
}

}  // namespace vtt::planner_node
