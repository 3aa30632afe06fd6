#include "tools/dds_probe/probe_samples.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dds/transport/message_types.hpp"

namespace vtt::probe {

namespace {

double value(int i, int k) { return detail::sample_value(i, k); }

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

template <>
msg::OccupancyGrid make_sample(int i) {
  msg::OccupancyGrid g;
  int k = 0;
  detail::fill_sample("", g, i, k);  // every field, then the ones validation relates
  g.info.resolution = 0.05F + static_cast<float>(i) * 0.01F;
  g.info.width = static_cast<std::uint32_t>(3 + i);
  g.info.height = static_cast<std::uint32_t>(2 + i % 3);
  g.info.origin.orientation = {0.0, 0.0, 0.0, 1.0};
  g.data.resize(std::size_t{g.info.width} * g.info.height);
  for (std::size_t c = 0; c < g.data.size(); ++c) {
    g.data[c] = static_cast<std::int8_t>(c % 3 == 0 ? -1 : c % 3 == 1 ? 0 : 100);
  }
  return g;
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
