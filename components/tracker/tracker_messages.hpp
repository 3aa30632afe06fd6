#pragma once
/// Conversions between the wire messages (dds/messages/vtt_msgs.hpp) and the core's types, and
/// the tracker's rviz markers and status. Times on the wire are ns since the epoch
/// (node/wire_time.hpp); the core tracker works in seconds since the node's epoch.
#include <cstdint>
#include <string>

#include "core/tracking/tracker.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::tracker_node {

/// The core tube of a tube message; throws std::invalid_argument naming the first box whose
/// intervals are empty or not finite, or an empty tube.
Tube tube_from_message(const msg::Tube& m);
/// The goal box of a tube message (theta may be entire).
StateBox goal_from_message(const msg::Tube& m);
/// A state box; throws std::invalid_argument for an empty or non-finite interval.
StateBox box_from_message(const msg::StateBox& b);

/// The wire command of a validated command: start = start_ns, the enclosure relative to start.
msg::Command command_message(const tracking::TrackerCommand& c, std::int64_t start_ns,
                             std::int64_t stamp_ns, std::uint64_t plan_id,
                             const std::string& frame_id);

/// rviz (config/rviz/README.md): DELETEALL, then the pose enclosure the cycle acted on
/// ("pose_enclosure", outline), the spline's reference point ("reference", one-point sphere list),
/// the whole spline ("spline", line strip) and the validated enclosure over the command's horizon
/// ("horizon_enclosure", box outlines).
msg::MarkerArray tracker_markers(const tracking::CycleReport& report, const StateBox& pose,
                                 const tracking::Tracker& tracker, std::int64_t stamp_ns,
                                 const std::string& frame_id);

}  // namespace vtt::tracker_node
