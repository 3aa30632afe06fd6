#pragma once
/// Writes an MCAP file the way rosbag2 (Jazzy, storage plugin mcap) does: profile "ros2", one
/// schema per type (name "pkg/msg/Type", encoding "ros2msg", the concatenated .msg text), one
/// channel per topic (message encoding "cdr", metadata "offered_qos_profiles" and
/// "topic_type_hash"), messages with their CDR payload including the 4-byte header. Thread-safe:
/// a recorder may write from several DDS callback threads.
#include <cstdint>
#include <map>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ros2/bag/qos_yaml.hpp"
#include "ros2/mcap/mcap_writer.hpp"

namespace vtt::ros2 {

class Rosbag2Writer {
 public:
  /// Creates `path`. Throws std::runtime_error when it cannot be written.
  explicit Rosbag2Writer(const std::string& path);

  /// Registers `topic` (ROS name, "/vtt/tube") of `type` ("vtt_msgs/msg/Tube") with the QoS its
  /// publishers offer. Throws std::out_of_range for a type vtt has no .msg for, and
  /// std::invalid_argument for a topic registered twice.
  void add_topic(std::string_view topic, std::string_view type,
                 const std::vector<OfferedQos>& offered);
  bool has_topic(std::string_view topic) const;

  /// Appends one message: `cdr` as received (encapsulation header included), `receive_ns` and
  /// `send_ns` since the Unix epoch (send = receive when unknown). Throws std::invalid_argument
  /// for an unregistered topic.
  void write(std::string_view topic, std::span<const std::uint8_t> cdr, std::int64_t receive_ns,
             std::int64_t send_ns);

  /// Writes the summary and footer. Idempotent.
  void close();
  std::uint64_t message_count() const;

 private:
  struct Topic {
    std::uint16_t channel = 0;
    std::uint32_t sequence = 0;
  };
  mutable std::mutex mutex_;
  mcap::McapWriter writer_;
  std::map<std::string, std::uint16_t, std::less<>> schemas_;  // type -> schema id
  std::map<std::string, Topic, std::less<>> topics_;
};

}  // namespace vtt::ros2
