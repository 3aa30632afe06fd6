#pragma once
// Non-trivial sample messages for the type support tests: every field set to a distinct value
// (so a swapped or dropped field shows), several elements in every sequence.
#include <cstdint>
#include <limits>
#include <string>

#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::msg::test {

inline Header header(std::int32_t sec, const std::string& frame) {
  return {Time{sec, 123'456'789U}, frame};
}

inline Interval interval(double centre, double radius) {
  return {centre - radius, centre + radius};
}

inline StateBox state_box(double x, double y, double theta) {
  return {interval(x, 0.01), interval(y, 0.02), interval(theta, 0.003)};
}

/// The golden example of the interop notes: stamp 1 s 2 ns, frame "map", x = 1.5, y = -2, w = 1.
inline PoseStamped golden_pose() {
  PoseStamped m;
  m.header = {Time{1, 2}, "map"};
  m.pose.position = {1.5, -2.0, 0.0};
  m.pose.orientation = {0.0, 0.0, 0.0, 1.0};
  return m;
}

inline PoseStamped pose_stamped(double k) {
  PoseStamped m;
  m.header = header(static_cast<std::int32_t>(k) + 7, "odom");
  m.pose.position = {k + 0.25, -k - 0.5, 3.75};
  m.pose.orientation = {0.1 * k, -0.2, 0.3, 0.9};
  return m;
}

inline Twist twist() { return {Vector3{0.5, -0.25, 0.125}, Vector3{-1e-3, 2e-3, 0.7}}; }

inline TwistStamped twist_stamped() { return {header(-3, "base_link"), twist()}; }

inline Path path() {
  Path m;
  m.header = header(11, "map");
  for (int i = 0; i < 4; ++i) {
    m.poses.push_back(pose_stamped(i));
  }
  return m;
}

inline Marker marker(std::int32_t id) {
  Marker m;
  m.header = header(5, "map");
  m.ns = "tube";
  m.id = id;
  m.type = Marker::kLineStrip;
  m.action = Marker::kAdd;
  m.pose = pose_stamped(id).pose;
  m.scale = {0.05, 0.06, 0.07};
  m.color = {0.1F, 0.2F, 0.3F, 0.4F};
  m.lifetime = {2, 500'000'000U};
  m.frame_locked = true;
  m.points = {{1, 2, 3}, {4, 5, 6}, {-7, -8, -9}};
  m.colors = {{1, 0, 0, 1}, {0, 1, 0, 0.5F}};
  m.texture_resource = "embedded://tex";
  m.texture.header = header(6, "cam");
  m.texture.format = "png";
  m.texture.data = {0x89, 0x50, 0x4e, 0x47, 0x00, 0xff};
  m.uv_coordinates = {{0.25F, 0.75F}, {1, 0}};
  m.text = "box 3";
  m.mesh_resource = "package://vtt/robot.dae";
  m.mesh_file.filename = "robot.dae";
  m.mesh_file.data = {1, 2, 3};
  m.mesh_use_embedded_materials = true;
  return m;
}

inline MarkerArray marker_array() { return {{marker(1), marker(2), Marker{}}}; }

inline DiagnosticArray diagnostic_array() {
  DiagnosticArray m;
  m.header = header(9, "");
  DiagnosticStatus s;
  s.level = DiagnosticStatus::kWarn;
  s.name = "tracker: validated check";
  s.message = "fallback: shorter horizon";
  s.hardware_id = "sim";
  s.values = {{"horizon_s", "0.05"}, {"box", "12"}};
  m.status = {s, DiagnosticStatus{DiagnosticStatus::kStale, "plant", "", "", {}}};
  return m;
}

inline Log log_record() {
  return {Time{1'700'000'000, 999'999'999U},
          Log::kWarn,
          "robot1.tracker",
          "pose deadline missed (3 misses)",
          "tracker_node.cpp",
          "run",
          161U};
}

inline Gid gid(std::uint8_t base) {
  Gid g;
  for (std::size_t i = 0; i < g.data.size(); ++i) {
    g.data[i] = static_cast<std::uint8_t>(base + i);
  }
  return g;
}

inline ParticipantEntitiesInfo participant_entities_info() {
  ParticipantEntitiesInfo m;
  m.gid = gid(0x10);
  m.node_entities_info_seq = {{"/", "planner", {gid(0x20), gid(0x30)}, {gid(0x40)}},
                              {"/robot1", "tracker", {}, {gid(0x50), gid(0x60)}}};
  return m;
}

inline Tube tube(int boxes) {
  Tube m;
  m.header = header(42, "map");
  m.plan_id = 0x0123'4567'89ab'cdefULL;
  m.workspace = {interval(5, 5), interval(4, 4)};
  m.obstacles = {{interval(2, 0.5), interval(3, 0.25)}, {interval(7, 1), interval(1, 0.5)}};
  m.initial = state_box(0.5, 0.5, 0.1);
  m.goal = {interval(9, 0.5),
            interval(7, 0.5),
            {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}};
  for (int i = 0; i < boxes; ++i) {
    const double t = 0.5 * i;
    TubeBox b;
    b.time = {t, t + 0.6};
    b.state = state_box(0.5 + i, 0.5 + 0.5 * i, 0.1 + 0.01 * i);
    b.flat = {interval(0.5 + i, 0.1), interval(0.5 + 0.5 * i, 0.1), interval(1, 0.05),
              interval(0.5, 0.05)};
    m.boxes.push_back(b);
  }
  return m;
}

inline StateEnclosure state_enclosure() {
  return {header(13, "map"), 77, state_box(1.25, -0.5, 0.3)};
}

inline Command command(int steps) {
  Command m;
  m.header = header(14, "map");
  m.seq = 1001;
  m.plan_id = 0x0123'4567'89ab'cdefULL;
  m.v = 0.8;
  m.u = -0.35;
  m.start = {14, 500'000'000U};
  m.horizon = {0, 100'000'000U};
  m.target_box = 3;
  for (int i = 0; i < steps; ++i) {
    const double t = 0.1 * i / steps;
    m.enclosure.push_back({{t, 0.1 * (i + 1) / steps}, state_box(1 + 0.01 * i, 2, 0.5)});
  }
  return m;
}

inline StateStamped state_stamped() { return {header(15, "map"), 1.0 / 3.0, -2.5e-7, 3.1}; }

}  // namespace vtt::msg::test
