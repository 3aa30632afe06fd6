#pragma once
/// The `offered_qos_profiles` channel metadata of rosbag2 (Jazzy, bag format version 9): a YAML
/// sequence of maps with string policies, durations as {sec, nsec}, infinity as
/// {sec: 9223372036, nsec: 854775807} (RMW_DURATION_INFINITE).
#include <string>
#include <string_view>
#include <vector>

#include "dds/transport/qos_profile.hpp"

namespace vtt::ros2 {

/// One offer as the DDS graph shows it: history is not discovered, so rosbag2 records
/// "history: unknown, depth: 0" for a remote publisher; pass `history_known` = true to write the
/// profile's own history (a local publisher).
struct OfferedQos {
  dds::QosProfile qos;
  bool history_known = false;
};

/// The YAML rosbag2 writes (yaml-cpp's Dump of the same node layout rosbag2 builds).
std::string offered_qos_profiles_yaml(const std::vector<OfferedQos>& offers);

/// Parses that YAML (also rosbag2's older integer-valued policies, versions <= 8). "unknown"
/// history becomes KEEP_LAST 10, durations equal to RMW's infinity or 0 become "infinite".
/// Throws std::invalid_argument naming the entry and key that are malformed.
std::vector<dds::QosProfile> parse_offered_qos_profiles(std::string_view yaml);

}  // namespace vtt::ros2
