#pragma once
// vtt_bag info: what `ros2 bag info` prints about a recording (files, size, storage, duration,
// start and end, message count, and per topic its type, count and serialization format).
#include <cstdint>
#include <iosfwd>
#include <string>

#include "ros2/mcap/mcap_reader.hpp"

namespace vtt::bag {

/// The summary of `file` (read and checked by mcap::read_mcap) in rosbag2's layout. Times are
/// the messages' log times (receive times, as rosbag2 records them), printed in the local time
/// zone and as seconds since the epoch with nanoseconds; `size_bytes` is the file's size.
std::string format_bag_info(const mcap::McapFile& file, const std::string& name,
                            std::uint64_t size_bytes);

/// Prints the summary of the MCAP file at `path`; returns the exit status (0). Throws
/// std::runtime_error for an unreadable or malformed file.
int info(const std::string& path, std::ostream& out);

}  // namespace vtt::bag
