#pragma once
/// Receiving the planner's tube from the topic for vtt_figure5 --live: a transient-local reader
/// on /vtt/tube (QoS profile "tube"), so a tube published before the tool started still arrives.
#include <optional>
#include <string>

#include "dds/messages/vtt_msgs.hpp"
#include "dds/transport/participant_options.hpp"
#include "scenario/tube_file.hpp"

namespace vtt::figure {

/// The first valid tube within `timeout_s` seconds, or nullopt. Throws std::runtime_error when DDS
/// refuses, vtt::config::ConfigError for a bad QoS file.
std::optional<msg::Tube> receive_tube(const dds::ParticipantOptions& options,
                                      const std::string& qos_file, double timeout_s);

/// The figure's view of a received tube (no edges: the wire carries only the boxes).
scenario::TubeFile tube_file_from(const msg::Tube& tube);

}  // namespace vtt::figure
