#pragma once
/// The 16-byte RTPS GUID of a participant or an endpoint (12-byte prefix + 4-byte entity id),
/// in wire order; ROS 2 calls it a gid (rmw_dds_common/Gid, ros_discovery_info).
#include <array>
#include <cstdint>
#include <string>

namespace vtt::dds {

using Guid = std::array<std::uint8_t, 16>;

/// "01.0f.2a....": dotted lowercase hex, for logs.
std::string to_string(const Guid& guid);

}  // namespace vtt::dds
