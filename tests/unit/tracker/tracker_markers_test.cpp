// Tracker markers (rviz, Fig 6): a cycle that tracked shows its reference point on the spline; a
// cycle that tried no moving command shows none (it used to draw a dot at the origin).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/plant/polyline_tube.hpp"
#include "tracker/tracker_messages.hpp"

namespace vtt::tracker_node {
namespace {

plant::PolylineTubeSpec corridor() {
  plant::PolylineTubeSpec s;
  s.waypoints = {{1.0, 1.0}, {1.0, 4.0}};  // x in [0.7, 1.3]
  return s;
}

StateBox pose_box(double x, double y, double th) {
  StateBox b;
  b << Interval(x - 0.02, x + 0.02), Interval(y - 0.02, y + 0.02), Interval(th - 0.01, th + 0.01);
  return b;
}

const msg::Marker* find_marker(const msg::MarkerArray& a, const std::string& ns) {
  const auto it = std::find_if(a.markers.begin(), a.markers.end(),
                               [&](const msg::Marker& m) { return m.ns == ns; });
  return it == a.markers.end() ? nullptr : &*it;
}

TEST(TrackerMarkers, ATrackingCycleShowsItsReferencePointInTheTube) {
  tracking::Tracker t({}, plant::make_polyline_tube(corridor()),
                      plant::goal_at_end(corridor(), 0.25));
  const StateBox pose = pose_box(1.0, 1.5, 1.5707963);
  const tracking::CycleReport r = t.cycle(pose, 10'000'000'000, 10'020'000'000);
  ASSERT_EQ(r.status, tracking::CycleStatus::kTracking) << r.reason;
  const msg::MarkerArray a = tracker_markers(r, pose, t, 10'020'000'000, "map");
  const msg::Marker* ref = find_marker(a, "reference");
  ASSERT_NE(ref, nullptr);
  ASSERT_EQ(ref->points.size(), 1U);
  EXPECT_GT(ref->points[0].x, 0.7);
  EXPECT_LT(ref->points[0].x, 1.3);
  EXPECT_GT(ref->points[0].y, 1.4);  // ahead of the robot, not the origin
  EXPECT_NE(find_marker(a, "horizon_enclosure"), nullptr);
}

TEST(TrackerMarkers, ACycleWithoutAMovingCandidateShowsNoReference) {
  tracking::Tracker t({}, plant::make_polyline_tube(corridor()),
                      plant::goal_at_end(corridor(), 0.25));
  const StateBox lost = pose_box(5.0, 1.5, 1.5707963);  // in no tube box
  const tracking::CycleReport r = t.cycle(lost, 10'000'000'000, 10'020'000'000);
  ASSERT_FALSE(r.reference.has_value()) << tracking::to_string(r.status);
  const msg::MarkerArray a = tracker_markers(r, lost, t, 10'020'000'000, "map");
  EXPECT_EQ(find_marker(a, "reference"), nullptr);
  EXPECT_NE(find_marker(a, "pose_enclosure"), nullptr);
}

}  // namespace
}  // namespace vtt::tracker_node
