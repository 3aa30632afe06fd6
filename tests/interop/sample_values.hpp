#pragma once
// Samples of every message type the transport carries, with values chosen to catch mistakes: every
// field distinct, negative zero, infinities where vtt uses them (a goal heading of [-inf, inf]),
// subnormal and extreme numbers, 64-bit integers beyond 2^53, empty and non-ASCII (UTF-8)
// strings, empty and long sequences, float32 values that are not exact in binary.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::test {

inline msg::Header header(int k, std::string frame) {
  return {{static_cast<std::int32_t>(1'700'000'000 + k), static_cast<std::uint32_t>(k * 1000 + 7)},
          std::move(frame)};
}
inline msg::Interval interval(double lo, double hi) { return {lo, hi}; }
inline msg::StateBox state_box(double x, double y, double th, double r) {
  return {interval(x - r, x + r), interval(y - r, y + r), interval(th - r / 10, th + r / 10)};
}

inline msg::PoseStamped pose_stamped(int k) {
  msg::PoseStamped m;
  m.header = header(k, k == 0 ? "" : "map");
  m.pose.position = {1.5 + k, -2.0 * k, k == 1 ? -0.0 : 1e-310};
  m.pose.orientation = {0.0, 0.0, std::sin(0.1 * k), std::cos(0.1 * k)};
  return m;
}

inline msg::Twist twist(int k) {
  return {{0.5 * k, -0.25, 1.0 / 3.0}, {-1e-300, std::numeric_limits<double>::max(), 0.7 * k}};
}

inline msg::TwistStamped twist_stamped(int k) { return {header(k, "base_link"), twist(k + 1)}; }

inline msg::Path path(int k) {
  msg::Path m;
  m.header = header(k, "map");
  for (int i = 0; i < 3 * k; ++i) {
    m.poses.push_back(pose_stamped(i + 1));
  }
  return m;
}

inline msg::Marker marker(int id) {
  msg::Marker m;
  m.header = header(id, "map");
  m.ns = id % 2 == 0 ? "tube" : "obstacles: 'quoted' \"too\"";
  m.id = -id;
  m.type = id % 2 == 0 ? msg::Marker::kLineStrip : msg::Marker::kCube;
  m.action = msg::Marker::kAdd;
  m.pose.position = {0.5 * id, 1.25, 0};
  m.scale = {0.05, 0.5 + id, 0.01};
  m.color = {0.1F, 0.2F, 0.3F, 1.0F / 3.0F};
  m.lifetime = {id, 500'000'000U};
  m.frame_locked = id % 2 == 1;
  for (int i = 0; i < id; ++i) {
    m.points.push_back({1.0 * i, -1.0 * i, 0.125});
    m.colors.push_back({1.0F, 0.5F, 0.25F, 0.1F * static_cast<float>(i)});
  }
  m.texture_resource = id == 1 ? "embedded://tex" : "";
  m.texture.header = header(id + 100, "cam");
  m.texture.format = "png";
  m.texture.data = {0x89, 0x50, 0x4e, 0x47, 0x00, 0xff};
  m.uv_coordinates = {{0.25F, 0.75F}, {1.0F, 0.1F}};
  m.text = "box µ ✓ " + std::to_string(id);
  m.mesh_resource = "package://vtt/robot.dae";
  m.mesh_file.filename = "robot.dae";
  m.mesh_file.data = std::vector<std::uint8_t>(static_cast<std::size_t>(id) * 3, 0x7f);
  m.mesh_use_embedded_materials = id == 2;
  return m;
}

inline msg::MarkerArray marker_array(int k) {
  msg::MarkerArray m;
  for (int i = 0; i <= k; ++i) {
    m.markers.push_back(marker(i + 1));
  }
  return m;
}

inline msg::DiagnosticArray diagnostic_array(int k) {
  msg::DiagnosticArray m;
  m.header = header(k, "");
  msg::DiagnosticStatus s;
  s.level = static_cast<std::uint8_t>(k % 4);
  s.name = "tracker: validated check";
  s.message = k == 0 ? "" : "fallback: shorter horizon";
  s.hardware_id = "sim";
  s.values = {{"horizon_s", "0.05"}, {"box", std::to_string(12 + k)}};
  m.status = {s, msg::DiagnosticStatus{msg::DiagnosticStatus::kStale, "plant", "", "", {}}};
  return m;
}

inline msg::Log log_record(int k) {
  msg::Log m;
  m.stamp = header(k, "").stamp;
  m.level = static_cast<std::uint8_t>(10 * (1 + k % 5));
  m.name = k == 0 ? "tracker" : "robot1.tracker";
  m.msg = k == 0 ? "" : "pose deadline missed (" + std::to_string(k) + " misses)";
  m.file = k == 1 ? "" : "components/tracker/tracker_node.cpp";
  m.function = "run";
  m.line = k == 2 ? 0U : 4'000'000'000U + static_cast<std::uint32_t>(k);
  return m;
}

inline msg::Gid gid(int base) {
  msg::Gid g;
  for (std::size_t i = 0; i < g.data.size(); ++i) {
    g.data[i] = static_cast<std::uint8_t>(base * 16 + static_cast<int>(i) + 200);
  }
  return g;
}

inline msg::ParticipantEntitiesInfo participant_entities_info(int k) {
  msg::ParticipantEntitiesInfo m;
  m.gid = gid(k);
  m.node_entities_info_seq = {{"/", "planner", {gid(k + 1), gid(k + 2)}, {gid(k + 3)}},
                              {"/robot1", "tracker", {}, {}}};
  return m;
}

inline msg::Tube tube(int k) {
  msg::Tube m;
  m.header = header(k, "map");
  m.plan_id = std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(k);
  m.workspace = {interval(0, 10), interval(-5, 5)};
  m.obstacles = {{interval(2, 3), interval(1, 1.5)}, {interval(6, 7.5), interval(-2, 0)}};
  m.initial = state_box(0.5, 0.5, 0.1, 0.01);
  m.goal = {
      interval(9, 9.5), interval(4, 4.5),
      interval(-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity())};
  for (int i = 0; i < 20 * k; ++i) {
    msg::TubeBox b;
    b.time = {0.1 * i, 0.1 * i + 0.15};
    b.state = state_box(0.5 + 0.4 * i, 0.5 + 0.1 * i, 0.1 + 0.001 * i, 0.05);
    b.flat = {interval(0.4 * i, 0.4 * i + 0.1), interval(0.1 * i, 0.1 * i + 0.1),
              interval(0.9, 1.1), interval(0.05, 0.15)};
    m.boxes.push_back(b);
  }
  return m;
}

inline msg::StateEnclosure state_enclosure(int k) {
  return {header(k, "map"), static_cast<std::uint64_t>(1) << (40 + k),
          state_box(1.25, -0.5, 0.3, 1e-9)};
}

inline msg::Command command(int k) {
  msg::Command m;
  m.header = header(k, "map");
  m.seq = 1001 + static_cast<std::uint64_t>(k);
  m.plan_id = 0x0123'4567'89ab'cdefULL;
  m.v = 0.8;
  m.u = -0.35 * k;
  m.start = {1'700'000'000 + k, 500'000'000U};
  m.horizon = {0, 100'000'000U};
  m.target_box = static_cast<std::uint32_t>(3 + k);
  for (int i = 0; i < 5 * k; ++i) {
    m.enclosure.push_back(
        {interval(0.01 * i, 0.01 * (i + 1)), state_box(0.1 * i, 0.2, 0.3, 0.001)});
  }
  return m;
}

inline msg::StateStamped state_stamped(int k) {
  return {header(k, "map"), 1.0 / 7.0 * k, -2.5, 3.14159265358979 - k};
}

}  // namespace vtt::test
