// Endpoint USER_DATA "typehash=...;" (ROS 2 Iron+), so ROS 2 tools see the type hash of every
// vtt endpoint. The hash comes from vtt::ros2 (REP 2011 over the embedded .msg definitions).
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include "dds/transport/ports.hpp"
#include "ros2/interfaces/type_hash.hpp"

namespace vtt::dds::detail {

std::string type_user_data(std::string_view ros_type) {
  static std::mutex mutex;
  static std::map<std::string, std::string, std::less<>> cache;
  const std::lock_guard lock(mutex);
  if (const auto it = cache.find(ros_type); it != cache.end()) {
    return it->second;
  }
  std::string value;
  try {
    value = ros2::endpoint_user_data(ros_type);
  } catch (const std::out_of_range&) {
    // No .msg for this type: send no hash, which ROS 2 reads as "unknown" (the zero hash).
  }
  cache.emplace(std::string(ros_type), value);
  return value;
}

}  // namespace vtt::dds::detail
