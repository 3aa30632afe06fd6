#include "tools/dds_probe/probe_samples.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dds/transport/message_types.hpp"

namespace vtt::probe {

namespace {

// A double that uses the whole mantissa and depends on (i, k).
double value(int i, int k) { return (i + 1) * 1.0 / 3.0 - k * 0.7071067811865476 + 1e-310 * k; }

msg::Interval interval(int i, int k) {
  const double lo = value(i, k);
  return {lo, lo + 0.25 + k * 1e-3};
}

msg::Header header(int i, std::string_view frame) {
  return {{1'700'000'000 + i, static_cast<std::uint32_t>(999'999'999 - i)},
          std::string(frame) + "_" + std::to_string(i) + "_\xc3\xa9\xe2\x82\xac"};
}

msg::StateBox state_box(int i, int k) {
  return {interval(i, k), interval(i, k + 1), interval(i, k + 2)};
}

msg::Pose pose(int i, int k) {
  return {{value(i, k), -value(i, k + 1), value(i, k + 2) * 1e6},
          {0.5 + i * 1e-3, -0.5, 0.25 * k, 0.125}};
}

msg::Marker marker(int i, int k) {
  msg::Marker m;
  m.header = header(i + k, "marker");
  m.ns = "ns" + std::to_string(k);
  m.id = -k - i;
  m.type = msg::Marker::kLineStrip;
  m.action = msg::Marker::kAdd;
  m.pose = pose(i, k);
  m.scale = {0.1, 0.2, 0.3 + i};
  m.color = {0.25F, 0.5F, 0.75F, 1.0F - static_cast<float>(k) / 16};
  m.lifetime = {k, static_cast<std::uint32_t>(i)};
  m.frame_locked = (k % 2) == 1;
  for (int p = 0; p < 3 + i; ++p) m.points.push_back({value(i, p), value(p, i), -1.0 * p});
  m.colors.push_back({0.1F, 0.2F, 0.3F, static_cast<float>(i)});
  m.texture_resource = "file:///t" + std::to_string(i);
  m.texture = {header(i, "tex"), "png", {0, 255, static_cast<std::uint8_t>(i)}};
  m.uv_coordinates = {{0.5F, static_cast<float>(k)}};
  m.text = k == 0 ? "" : "text \"" + std::to_string(i) + "\"\n";
  m.mesh_resource = "package://m" + std::to_string(k);
  m.mesh_file = {"mesh.stl", {1, 2, 3, static_cast<std::uint8_t>(k)}};
  m.mesh_use_embedded_materials = (k % 2) == 0;
  return m;
}

msg::Tube tube(int i, std::size_t boxes) {
  msg::Tube t;
  t.header = header(i, "map");
  t.plan_id = 0x1234'5678'9abc'def0ULL + static_cast<std::uint64_t>(i);
  t.workspace = {{-10, 10}, {-5.5, 5.5 + i}};
  for (int k = 0; k < 2 + i; ++k) t.obstacles.push_back({interval(i, k), interval(k, i)});
  t.initial = state_box(i, 0);
  t.goal = {interval(i, 7),
            interval(i, 8),
            {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}};
  for (std::size_t k = 0; k < boxes; ++k) {
    const double start = 0.1 * static_cast<double>(k);
    const int kk = static_cast<int>(k);
    t.boxes.push_back({{start, start + 0.15},
                       state_box(i, kk),
                       {interval(i, kk), interval(i, kk + 1), interval(kk, i), interval(kk, 1)}});
  }
  return t;
}

}  // namespace

template <>
msg::PoseStamped make_sample(int i) {
  return {header(i, "map"), pose(i, 1)};
}
template <>
msg::Twist make_sample(int i) {
  return {{value(i, 1), value(i, 2), value(i, 3)}, {-value(i, 4), 0.5, 1e300}};
}
template <>
msg::TwistStamped make_sample(int i) {
  return {header(i, "base_link"), make_sample<msg::Twist>(i + 1)};
}
template <>
msg::Path make_sample(int i) {
  msg::Path p{header(i, "map"), {}};
  for (int k = 0; k < 4 + i; ++k) p.poses.push_back({header(k, "p"), pose(i, k)});
  return p;
}
template <>
msg::MarkerArray make_sample(int i) {
  msg::MarkerArray a;
  for (int k = 0; k < 3; ++k) a.markers.push_back(marker(i, k));
  return a;
}
template <>
msg::DiagnosticArray make_sample(int i) {
  msg::DiagnosticArray d{header(i, "diag"), {}};
  for (int k = 0; k < 2 + i % 3; ++k) {
    d.status.push_back({static_cast<std::uint8_t>(k % 4),
                        "/vtt/node" + std::to_string(k),
                        "message " + std::to_string(i),
                        "hw" + std::to_string(k),
                        {{"key", "value " + std::to_string(k)}, {"", ""}}});
  }
  return d;
}
template <>
msg::Log make_sample(int i) {
  constexpr std::array<std::uint8_t, 5> kLevels = {
      msg::Log::kDebug, msg::Log::kInfo, msg::Log::kWarn, msg::Log::kError, msg::Log::kFatal};
  return {{1'700'000'000 + i, 999'999'999U - static_cast<std::uint32_t>(i)},
          kLevels.at(static_cast<std::size_t>(i) % kLevels.size()),
          "robot" + std::to_string(i) + ".tracker",
          "pose deadline missed " + std::to_string(i) + " times",
          "components/tracker/tracker_node.cpp",
          "run",
          161U + static_cast<std::uint32_t>(i)};
}
template <>
msg::ParticipantEntitiesInfo make_sample(int i) {
  msg::ParticipantEntitiesInfo info;
  for (std::size_t b = 0; b < info.gid.data.size(); ++b) {
    info.gid.data[b] = static_cast<std::uint8_t>(i * 16 + static_cast<int>(b));
  }
  for (int n = 0; n < 2; ++n) {
    msg::NodeEntitiesInfo node{"/ns" + std::to_string(i), "node_" + std::to_string(n), {}, {}};
    for (int e = 0; e < n + 1; ++e) {
      msg::Gid g;
      g.data.fill(static_cast<std::uint8_t>(0xa0 + e + i));
      node.reader_gid_seq.push_back(g);
      g.data[15] = 0x03;
      node.writer_gid_seq.push_back(g);
    }
    info.node_entities_info_seq.push_back(node);
  }
  return info;
}
template <>
msg::Tube make_sample(int i) {
  return tube(i, static_cast<std::size_t>(i) + 3);
}
template <>
msg::StateEnclosure make_sample(int i) {
  return {header(i, "map"), 0xffff'ffff'0000'0000ULL + static_cast<std::uint64_t>(i),
          state_box(i, 3)};
}
template <>
msg::Command make_sample(int i) {
  msg::Command c;
  c.header = header(i, "map");
  c.seq = 1'000'000ULL + static_cast<std::uint64_t>(i);
  c.plan_id = 77 + static_cast<std::uint64_t>(i);
  c.v = value(i, 1);
  c.u = -value(i, 2);
  c.start = {1'700'000'001 + i, 5};
  c.horizon = {0, 200'000'000};
  c.target_box = static_cast<std::uint32_t>(40 + i);
  for (int k = 0; k < 4; ++k) {
    c.enclosure.push_back({{0.05 * k, 0.05 * (k + 1)}, state_box(i, k)});
  }
  return c;
}
template <>
msg::StateStamped make_sample(int i) {
  return {header(i, "map"), value(i, 1), -value(i, 2), value(i, 3) - 3.0};
}

msg::Tube make_large_tube(int index, std::size_t boxes) { return tube(index, boxes); }

namespace {
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
void spoil(msg::Interval& i, Corruption c) {
  if (c == Corruption::kNan) {
    i.lower = kNan;
  } else if (c == Corruption::kInvertedInterval) {
    std::swap(i.lower, i.upper);
  }
}
}  // namespace

template <class T>
bool corrupt(T& sample, Corruption c) {
  if (c == Corruption::kNone) return true;
  if constexpr (std::is_same_v<T, msg::Tube>) {
    spoil(sample.boxes.at(1).state.x, c);
    return true;
  } else if constexpr (std::is_same_v<T, msg::StateEnclosure>) {
    spoil(sample.box.theta, c);
    return true;
  } else if constexpr (std::is_same_v<T, msg::Command>) {
    spoil(sample.enclosure.at(2).box.y, c);
    return true;
  } else {
    return false;
  }
}

// NOLINTBEGIN(bugprone-macro-parentheses): T is a type in template arguments
#define VTT_INSTANTIATE(T) template bool corrupt<T>(T&, Corruption);
VTT_DDS_FOR_EACH_MESSAGE_TYPE(VTT_INSTANTIATE)
#undef VTT_INSTANTIATE
// NOLINTEND(bugprone-macro-parentheses)

Corruption parse_corruption(std::string_view text) {
  if (text == "none") return Corruption::kNone;
  if (text == "nan") return Corruption::kNan;
  if (text == "inverted") return Corruption::kInvertedInterval;
  throw std::invalid_argument("unknown corruption '" + std::string(text) +
                              "' (none | nan | inverted)");
}

}  // namespace vtt::probe
