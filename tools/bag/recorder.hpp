#pragma once
// vtt_bag record: subscribes to ROS topics as they are discovered and writes them to MCAP in
// rosbag2's layout (ros2 bag record -o FILE [-a | TOPIC...]).
#include <cstdint>
#include <string>
#include <vector>

#include "dds/transport/participant_options.hpp"

namespace vtt::bag {

struct RecordOptions {
  std::string output;               ///< .mcap file
  std::vector<std::string> topics;  ///< ROS names; empty with `all`
  bool all = false;
  bool include_hidden = false;
  double duration_s = 0;           ///< stop after this long (0: until SIGINT/SIGTERM)
  std::uint64_t max_messages = 0;  ///< stop after this many (0: no limit)
};

/// Records until a stop condition or a signal; returns the process exit status (0 when at least
/// one message was recorded). Throws std::runtime_error for an unwritable file or a DDS failure.
int record(const RecordOptions& options, const dds::ParticipantOptions& participant);

}  // namespace vtt::bag
