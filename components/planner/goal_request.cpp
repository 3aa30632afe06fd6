#include "planner/goal_request.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

namespace vtt::planner_node {

namespace {

constexpr double kQuaternionTolerance = 1e-3;

std::string text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

/// [lo, hi] moved inward by one ulp each (a subset of the exact interval lo..hi of reals).
Interval inward(double lo, double hi) {
  return {std::nextafter(lo, std::numeric_limits<double>::infinity()),
          std::nextafter(hi, -std::numeric_limits<double>::infinity())};
}

}  // namespace

GoalDecision goal_from_pose(const msg::PoseStamped& pose, const Scenario& scenario,
                            const GoalSettings& settings) {
  const auto refuse = [](std::string why) { return GoalDecision{std::nullopt, std::move(why)}; };
  if (pose.header.frame_id != settings.frame_id) {
    return refuse("goal in frame '" + pose.header.frame_id + "', the planner plans in '" +
                  settings.frame_id + "'");
  }
  const msg::Point& p = pose.pose.position;
  const msg::Quaternion& q = pose.pose.orientation;
  for (const double v : {p.x, p.y, p.z, q.x, q.y, q.z, q.w}) {
    if (!std::isfinite(v)) return refuse("goal pose holds a number that is not finite");
  }
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (std::abs(norm - 1.0) > kQuaternionTolerance || std::abs(q.x) > kQuaternionTolerance ||
      std::abs(q.y) > kQuaternionTolerance) {
    return refuse("goal orientation (" + text(q.x) + ", " + text(q.y) + ", " + text(q.z) + ", " +
                  text(q.w) + ") is not a unit rotation about z");
  }
  if (!(scenario.workspace(0).contains(p.x) && scenario.workspace(1).contains(p.y))) {
    return refuse("goal (" + text(p.x) + ", " + text(p.y) + ") is outside the map/workspace x " +
                  text(scenario.workspace(0).lower()) + ".." + text(scenario.workspace(0).upper()) +
                  ", y " + text(scenario.workspace(1).lower()) + ".." +
                  text(scenario.workspace(1).upper()));
  }
  for (std::size_t k = 0; k < scenario.obstacles.size(); ++k) {
    const PlanarBox& o = scenario.obstacles[k];
    if (o(0).contains(p.x) && o(1).contains(p.y)) {
      return refuse("goal (" + text(p.x) + ", " + text(p.y) + ") is inside obstacle " +
                    std::to_string(k) + " (x " + text(o(0).lower()) + ".." + text(o(0).upper()) +
                    ", y " + text(o(1).lower()) + ".." + text(o(1).upper()) + ")");
    }
  }
  const double tol = settings.tolerance_m;
  // The tube's last box holds the nominal end +- the tracking margin: a goal box narrower than
  // that can never be reached, and the planner would only spend its budget finding out.
  const PoseHalfWidths& margin = scenario.tracking_margin;
  if (!(tol > std::max(margin.x, margin.y))) {
    return refuse("goal tolerance " + text(tol) +
                  " m is not above the scenario's tracking margin (" + text(margin.x) + " m, " +
                  text(margin.y) + " m): no tube box fits in the goal box; raise goal_tolerance_m");
  }
  StateBox goal;
  goal(0) = intersect(inward(p.x - tol, p.x + tol), scenario.workspace(0));
  goal(1) = intersect(inward(p.y - tol, p.y + tol), scenario.workspace(1));
  if (std::isinf(settings.heading_tolerance_rad)) {
    goal(2) = Interval::entire();
  } else {
    const double yaw =
        std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
    goal(2) = inward(yaw - settings.heading_tolerance_rad, yaw + settings.heading_tolerance_rad);
  }
  return {goal, ""};
}

StateBox start_from_enclosure(const msg::StateEnclosure& pose) {
  const auto grown = [](const msg::Interval& i) {
    const Interval exact(i.lower, i.upper);
    const Interval width = Interval(i.upper) - Interval(i.lower);  // outward: at least the width
    return exact + Interval(-width.upper(), width.upper());
  };
  StateBox start;
  start(0) = grown(pose.box.x);
  start(1) = grown(pose.box.y);
  start(2) = grown(pose.box.theta);
  return start;
}

}  // namespace vtt::planner_node
