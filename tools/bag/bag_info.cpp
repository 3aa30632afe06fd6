#include "tools/bag/bag_info.hpp"

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

namespace vtt::bag {
namespace {

constexpr std::uint64_t kNsPerS = 1'000'000'000;
constexpr int kIndent = 19;  // "Topic information: ", the longest label, as rosbag2 aligns

// "12.345678901": seconds with every nanosecond.
std::string seconds_text(std::uint64_t ns) {
  std::ostringstream s;
  s << ns / kNsPerS << "." << std::setw(9) << std::setfill('0') << ns % kNsPerS;
  return s.str();
}

// "Dec 22 2026 10:48:33.123456789 (1797929313.123456789)", local time as rosbag2 prints it.
std::string time_point_text(std::uint64_t ns) {
  const auto seconds = static_cast<std::time_t>(ns / kNsPerS);
  std::tm local{};
  ::localtime_r(&seconds, &local);
  std::ostringstream s;
  s << std::put_time(&local, "%b %e %Y %H:%M:%S") << "." << std::setw(9) << std::setfill('0')
    << ns % kNsPerS << " (" << seconds_text(ns) << ")";
  return s.str();
}

// 512 B, 15.2 KiB, 3.0 MiB: rosbag2's rounding.
std::string size_text(std::uint64_t bytes) {
  static constexpr const char* kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  auto size = static_cast<double>(bytes);
  std::size_t unit = 0;
  while (size >= 1024 && unit + 1 < std::size(kUnits)) {
    size /= 1024;
    ++unit;
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(unit == 0 ? 0 : 1) << size << " " << kUnits[unit];
  return s.str();
}

// rosbag2 writes its distribution into a "rosbag2" metadata record; vtt_bag does not.
std::string ros_distro(const mcap::McapFile& file) {
  for (const auto& m : file.metadata) {
    const auto it = m.metadata.find("ROS_DISTRO");
    if (m.name == "rosbag2" && it != m.metadata.end() && !it->second.empty()) {
      return it->second;
    }
  }
  return "unknown";
}

}  // namespace

std::string format_bag_info(const mcap::McapFile& file, const std::string& name,
                            std::uint64_t size_bytes) {
  std::map<std::uint16_t, std::uint64_t> counts;
  std::uint64_t start = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t end = 0;
  for (const auto& m : file.messages) {
    ++counts[m.channel_id];
    start = std::min(start, m.log_time);
    end = std::max(end, m.log_time);
  }
  if (file.messages.empty()) {
    start = end = 0;
  }
  const std::string pad(kIndent, ' ');
  std::ostringstream out;
  out << "\nFiles:             " << name << "\n"
      << "Bag size:          " << size_text(size_bytes) << "\n"
      << "Storage id:        mcap\n"
      << "ROS Distro:        " << ros_distro(file) << "\n"
      << "Duration:          " << seconds_text(end - start) << "s\n"
      << "Start:             " << time_point_text(start) << "\n"
      << "End:               " << time_point_text(end) << "\n"
      << "Messages:          " << file.messages.size() << "\n"
      << "Topic information: ";
  bool first = true;
  for (const auto& [id, channel] : file.channels) {
    const auto schema = file.schemas.find(channel.schema_id);
    out << (first ? "" : pad) << "Topic: " << channel.topic
        << " | Type: " << (schema == file.schemas.end() ? "" : schema->second.name)
        << " | Count: " << counts[id] << " | Serialization Format: " << channel.message_encoding
        << "\n";
    first = false;
  }
  if (first) {
    out << "\n";
  }
  return out.str();
}

int info(const std::string& path, std::ostream& out) {
  const mcap::McapFile file = mcap::read_mcap(path);
  out << format_bag_info(file, std::filesystem::path(path).filename().string(),
                         std::filesystem::file_size(path));
  return 0;
}

}  // namespace vtt::bag
