// Edge validation of received vtt messages (see traits.hpp): every number the method will use
// is checked for NaN/inf, every interval for lower <= upper, every size against limits.hpp.
#include <cmath>
#include <cstddef>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include "dds/messages/limits.hpp"
#include "dds/messages/traits.hpp"

namespace vtt::msg {
namespace {

using Problem = std::optional<std::string>;

std::string show(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string indexed(std::string_view field, std::size_t i) {
  return std::string(field) + "[" + std::to_string(i) + "]";
}

Problem check_finite(const std::string& field, double v) {
  if (std::isfinite(v)) {
    return std::nullopt;
  }
  return field + ": " + show(v) + " is not a finite number";
}

/// `unbounded_ok`: the bounds may be infinite (never NaN), e.g. a goal heading of [-inf, inf].
Problem check_interval(const std::string& field, const Interval& i, bool unbounded_ok = false) {
  if (std::isnan(i.lower) || std::isnan(i.upper)) {
    return field + ": NaN bound [" + show(i.lower) + ", " + show(i.upper) + "]";
  }
  if (!unbounded_ok && (std::isinf(i.lower) || std::isinf(i.upper))) {
    return field + ": infinite bound [" + show(i.lower) + ", " + show(i.upper) + "]";
  }
  if (i.lower > i.upper) {
    return field + ": lower " + show(i.lower) + " > upper " + show(i.upper);
  }
  return std::nullopt;
}

Problem check_box(const std::string& field, const StateBox& b, bool theta_unbounded_ok = false) {
  if (auto p = check_interval(field + ".x", b.x)) {
    return p;
  }
  if (auto p = check_interval(field + ".y", b.y)) {
    return p;
  }
  return check_interval(field + ".theta", b.theta, theta_unbounded_ok);
}

Problem check_box(const std::string& field, const PlanarBox& b) {
  if (auto p = check_interval(field + ".x", b.x)) {
    return p;
  }
  return check_interval(field + ".y", b.y);
}

Problem check_box(const std::string& field, const FlatOutputBox& b) {
  for (const auto& [name, i] : {std::pair{".z1", &b.z1}, std::pair{".z2", &b.z2},
                                std::pair{".dz1", &b.dz1}, std::pair{".dz2", &b.dz2}}) {
    if (auto p = check_interval(field + name, *i)) {
      return p;
    }
  }
  return std::nullopt;
}

Problem check_nanosec(const std::string& field, std::uint32_t nanosec) {
  if (nanosec < kNanosecondsPerSecond) {
    return std::nullopt;
  }
  return field + ".nanosec: " + std::to_string(nanosec) + " is not below 10^9";
}

// A NUL inside a CDR string is representable in the bytes but not a string to everyone: Cyclone
// and every C reader cut it there, Fast DDS keeps it, so two readers would see different frames,
// and the sample cannot be re-sent (msg::check_wire_string refuses it). Found by the messages
// fuzzer (tests/fuzz).
Problem check_text(std::string_view field, const std::string& text) {
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    return std::string(field) + ": NUL character at " + std::to_string(nul) + " of " +
           std::to_string(text.size());
  }
  return std::nullopt;
}

Problem check_header(const Header& h) {
  if (auto p = check_text("header.frame_id", h.frame_id)) {
    return p;
  }
  return check_nanosec("header.stamp", h.stamp.nanosec);
}

Problem check_size(const std::string& field, std::size_t size, std::size_t min, std::size_t max) {
  if (size < min || size > max) {
    return field + ": " + std::to_string(size) + " elements, expected " + std::to_string(min) +
           " to " + std::to_string(max);
  }
  return std::nullopt;
}

/// Exactly whether t >= d (seconds), with no rounding error: a Duration of 0.5 s must be
/// covered by an enclosure ending at 0.5. Precondition: d.sec >= 0, d.nanosec < 10^9, t finite.
bool reaches(double t, const Duration& d) {
  const double sec = d.sec;
  if (t >= sec + 1) {
    return true;
  }
  if (t < sec) {
    return false;
  }
  // sec <= t < sec + 1: t - sec is exact (Sterbenz for sec >= 1, trivially for sec = 0), and
  // fma gives the exact error of r * 1e9, so r * 1e9 = p + e exactly.
  const double r = t - sec;
  const double p = r * 1e9;
  const double e = std::fma(r, 1e9, -p);
  const double ns = d.nanosec;
  return p > ns || (p == ns && e >= 0);
}

/// Time intervals of consecutive elements must be ordered and leave no gap: each starts no later
/// than the previous one ends, and not before the previous one starts.
template <class Element>
Problem check_time_chain(std::string_view field, const std::vector<Element>& v) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    const Interval& prev = v[i - 1].time;
    const Interval& cur = v[i].time;
    if (cur.lower < prev.lower || cur.lower > prev.upper) {
      return indexed(field, i) + ".time: [" + show(cur.lower) + ", " + show(cur.upper) +
             "] does not follow " + indexed(field, i - 1) + ".time [" + show(prev.lower) + ", " +
             show(prev.upper) + "] without a gap";
    }
  }
  return std::nullopt;
}

Problem check_tube_box(std::size_t i, const TubeBox& b) {
  if (auto p = check_interval(indexed("boxes", i) + ".time", b.time)) {
    return p;
  }
  if (auto p = check_box(indexed("boxes", i) + ".state", b.state)) {
    return p;
  }
  return check_box(indexed("boxes", i) + ".flat", b.flat);
}

}  // namespace

std::optional<std::string> validate(const Tube& m) {
  if (auto p = check_header(m.header)) {
    return p;
  }
  if (auto p = check_box("workspace", m.workspace)) {
    return p;
  }
  if (auto p = check_size("obstacles", m.obstacles.size(), 0, kMaxTubeObstacles)) {
    return p;
  }
  for (std::size_t i = 0; i < m.obstacles.size(); ++i) {
    if (auto p = check_box(indexed("obstacles", i), m.obstacles[i])) {
      return p;
    }
  }
  if (auto p = check_box("initial", m.initial)) {
    return p;
  }
  if (auto p = check_box("goal", m.goal, /*theta_unbounded_ok=*/true)) {
    return p;
  }
  if (auto p = check_size("boxes", m.boxes.size(), 1, kMaxTubeBoxes)) {
    return p;
  }
  for (std::size_t i = 0; i < m.boxes.size(); ++i) {
    if (auto p = check_tube_box(i, m.boxes[i])) {
      return p;
    }
  }
  return check_time_chain("boxes", m.boxes);
}

std::optional<std::string> validate(const StateEnclosure& m) {
  if (auto p = check_header(m.header)) {
    return p;
  }
  return check_box("box", m.box);
}

std::optional<std::string> validate(const Command& m) {
  if (auto p = check_header(m.header)) {
    return p;
  }
  if (auto p = check_finite("v", m.v)) {
    return p;
  }
  if (auto p = check_finite("u", m.u)) {
    return p;
  }
  if (auto p = check_nanosec("start", m.start.nanosec)) {
    return p;
  }
  if (auto p = check_nanosec("horizon", m.horizon.nanosec)) {
    return p;
  }
  if (m.horizon.sec < 0 || (m.horizon.sec == 0 && m.horizon.nanosec == 0)) {
    return "horizon: " + std::to_string(m.horizon.sec) + " s " + std::to_string(m.horizon.nanosec) +
           " ns is not positive";
  }
  if (auto p = check_size("enclosure", m.enclosure.size(), 1, kMaxCommandEnclosureSteps)) {
    return p;
  }
  for (std::size_t i = 0; i < m.enclosure.size(); ++i) {
    if (auto p = check_interval(indexed("enclosure", i) + ".time", m.enclosure[i].time)) {
      return p;
    }
    if (auto p = check_box(indexed("enclosure", i) + ".box", m.enclosure[i].box)) {
      return p;
    }
  }
  if (auto p = check_time_chain("enclosure", m.enclosure)) {
    return p;
  }
  // The enclosure justifies the command only if it covers the whole window [0, horizon].
  const Interval covered{m.enclosure.front().time.lower, m.enclosure.back().time.upper};
  if (covered.lower > 0 || !reaches(covered.upper, m.horizon)) {
    return "enclosure: covers [" + show(covered.lower) + ", " + show(covered.upper) +
           "] s, not the whole horizon [0, " + std::to_string(m.horizon.sec) + " s " +
           std::to_string(m.horizon.nanosec) + " ns]";
  }
  return std::nullopt;
}

std::optional<std::string> validate(const StateStamped& m) {
  if (auto p = check_header(m.header)) {
    return p;
  }
  if (auto p = check_finite("x", m.x)) {
    return p;
  }
  if (auto p = check_finite("y", m.y)) {
    return p;
  }
  return check_finite("theta", m.theta);
}

// rqt_console and ros2 topic echo show the level by name: only rcutils' five severities are
// records (UNSET, 0, is a logger setting, never a record's level).
std::optional<std::string> validate(const Log& m) {
  if (auto p = check_nanosec("stamp", m.stamp.nanosec)) {
    return p;
  }
  if (m.level != Log::kDebug && m.level != Log::kInfo && m.level != Log::kWarn &&
      m.level != Log::kError && m.level != Log::kFatal) {
    return "level: " + std::to_string(m.level) +
           " is not DEBUG, INFO, WARN, ERROR or FATAL (10 to 50)";
  }
  for (const auto& [field, text] :
       {std::pair{"name", &m.name}, std::pair{"msg", &m.msg}, std::pair{"file", &m.file},
        std::pair{"function", &m.function}}) {
    if (auto p = check_text(field, *text)) {
      return p;
    }
  }
  return std::nullopt;
}

std::optional<std::string> validate(const OccupancyGrid& m) {
  if (auto p = check_header(m.header)) {
    return p;
  }
  const MapMetaData& info = m.info;
  if (!(std::isfinite(info.resolution) && info.resolution > 0)) {
    return "info.resolution: " + show(info.resolution) + " is not a finite number > 0";
  }
  const Point& o = info.origin.position;
  const Quaternion& q = info.origin.orientation;
  for (const auto& [field, v] :
       {std::pair{"info.origin.position.x", o.x}, std::pair{"info.origin.position.y", o.y},
        std::pair{"info.origin.position.z", o.z}, std::pair{"info.origin.orientation.x", q.x},
        std::pair{"info.origin.orientation.y", q.y}, std::pair{"info.origin.orientation.z", q.z},
        std::pair{"info.origin.orientation.w", q.w}}) {
    if (auto p = check_finite(field, v)) {
      return p;
    }
  }
  const std::uint64_t cells = std::uint64_t{info.width} * std::uint64_t{info.height};
  if (cells > kMaxMapCells) {
    return "info: " + std::to_string(info.width) + " x " + std::to_string(info.height) +
           " cells exceed the limit of " + std::to_string(kMaxMapCells);
  }
  if (m.data.size() != cells) {
    return "data: " + std::to_string(m.data.size()) + " cells for a " + std::to_string(info.width) +
           " x " + std::to_string(info.height) + " map";
  }
  return std::nullopt;
}

}  // namespace vtt::msg
