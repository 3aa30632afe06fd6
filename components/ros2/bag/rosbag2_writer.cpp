#include "ros2/bag/rosbag2_writer.hpp"

#include <stdexcept>

#include "ros2/interfaces/message_definitions.hpp"
#include "ros2/interfaces/type_hash.hpp"

namespace vtt::ros2 {

Rosbag2Writer::Rosbag2Writer(const std::string& path)
    : writer_(path, {.profile = "ros2", .library = "vtt_bag (rosbag2 MCAP layout)"}) {}

void Rosbag2Writer::add_topic(std::string_view topic, std::string_view type,
                              const std::vector<OfferedQos>& offered) {
  const std::string name = normalize_type_name(type);
  const std::lock_guard lock(mutex_);
  if (topics_.contains(topic)) {
    throw std::invalid_argument("topic " + std::string(topic) + " registered twice");
  }
  auto schema = schemas_.find(name);
  if (schema == schemas_.end()) {
    schema =
        schemas_.emplace(name, writer_.add_schema(name, "ros2msg", full_message_text(name))).first;
  }
  const auto channel =
      writer_.add_channel(schema->second, topic, "cdr",
                          {{"offered_qos_profiles", offered_qos_profiles_yaml(offered)},
                           {"topic_type_hash", type_hash(name)}});
  topics_.emplace(std::string(topic), Topic{channel, 0});
}

bool Rosbag2Writer::has_topic(std::string_view topic) const {
  const std::lock_guard lock(mutex_);
  return topics_.contains(topic);
}

void Rosbag2Writer::write(std::string_view topic, std::span<const std::uint8_t> cdr,
                          std::int64_t receive_ns, std::int64_t send_ns) {
  const std::lock_guard lock(mutex_);
  const auto it = topics_.find(topic);
  if (it == topics_.end()) {
    throw std::invalid_argument("write on unregistered topic " + std::string(topic));
  }
  mcap::Message m;
  m.channel_id = it->second.channel;
  m.sequence = ++it->second.sequence;
  m.log_time = static_cast<std::uint64_t>(receive_ns);
  m.publish_time = static_cast<std::uint64_t>(send_ns);
  m.data.assign(cdr.begin(), cdr.end());
  writer_.write(m);
}

void Rosbag2Writer::close() {
  const std::lock_guard lock(mutex_);
  writer_.close();
}

std::uint64_t Rosbag2Writer::message_count() const {
  const std::lock_guard lock(mutex_);
  return writer_.message_count();
}

}  // namespace vtt::ros2
