#pragma once
/// What the demo monitor collects from the running system: the tube, every ground-truth sample,
/// the centres of the pose enclosures, the tracker's reference points, the commands seen and the
/// last status of every node. Plain data, so the summary and the figure are computed from a
/// snapshot without any middleware.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::demo {

struct TruthSample {
  std::int64_t stamp_ns = 0;
  double x = 0, y = 0, theta = 0;
};

struct Point2 {
  double x = 0, y = 0;
  friend bool operator==(const Point2&, const Point2&) = default;
  friend auto operator<=>(const Point2&, const Point2&) = default;
};

struct RunRecord {
  std::optional<msg::Tube> tube;  ///< the last tube received
  std::uint64_t tubes_received = 0;
  std::vector<TruthSample> truth;        ///< every ground-truth sample, in arrival order
  std::vector<Point2> pose_centres;      ///< midpoints of the pose enclosures (x, y)
  std::vector<Point2> reference_points;  ///< the tracker's reference points, deduplicated
  std::uint64_t commands_seen = 0;       ///< commands on /vtt/cmd seen by the monitor
  /// The last DiagnosticStatus of every node, by status name ("/plant", "/tracker", ...).
  std::map<std::string, msg::DiagnosticStatus> status;
  std::int64_t first_motion_ns = 0;  ///< first ground-truth sample that differs from the start
  std::int64_t last_truth_ns = 0;
};

/// The value of `key` in a status, if present.
std::optional<std::string> status_value(const msg::DiagnosticStatus& s, std::string_view key);
/// The value as an unsigned integer, or `fallback` when absent or not a number.
std::uint64_t status_count(const msg::DiagnosticStatus& s, std::string_view key,
                           std::uint64_t fallback = 0);

}  // namespace vtt::demo
