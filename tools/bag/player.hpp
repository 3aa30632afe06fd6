#pragma once
// vtt_bag play: republishes an MCAP file's messages with their recorded timing (ros2 bag play).
#include <string>
#include <vector>

#include "dds/transport/participant_options.hpp"

namespace vtt::bag {

struct PlayOptions {
  std::string input;                  ///< .mcap file
  std::vector<std::string> topics;    ///< only these (empty: all)
  double rate = 1.0;                  ///< playback speed factor, > 0
  double wait_for_subscribers_s = 0;  ///< wait up to this long for a subscriber on every topic
};

/// Plays the file once; returns the exit status (0 when every message was published). Throws
/// std::runtime_error for an unreadable or malformed file.
int play(const PlayOptions& options, const dds::ParticipantOptions& participant);

}  // namespace vtt::bag
