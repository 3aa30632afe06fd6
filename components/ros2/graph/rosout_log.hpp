#pragma once
/// What makes a node's log visible to `ros2 topic echo /rosout` and rqt_console: every record
/// its Logger prints is also published as rcl_interfaces/msg/Log on /rosout (DDS topic
/// rt/rosout, absolute: the same for every namespace), with rcl's QoS, and the writer is listed
/// in the node's ros_discovery_info.
///
///   config::NodeLog log(identity, args, config::LogSeverity::kWarn);
///   ros2::RosoutLog rosout(log.logger(), participant, graph);
///   log.out() << "tracker ready\n";  // printed, and published on /rosout
#include "config/log_format.hpp"
#include "config/logger.hpp"
#include "dds/messages/standard.hpp"
#include "dds/transport/participant.hpp"
#include "ros2/graph/node_graph.hpp"

namespace vtt::ros2 {

/// The ROS topic of every node's log.
inline constexpr std::string_view kRosoutTopic = "/rosout";

/// rcl's rcl_qos_profile_rosout_default: reliable, transient local, keep last 1000, lifespan
/// 10 s (a late rqt_console gets the last 10 s of each node).
dds::QosProfile rosout_qos();

/// The Log message of `record`: level is the severity's number (DEBUG 10 ... FATAL 50), stamp
/// the record's wall-clock time.
msg::Log to_log_message(const config::LogRecord& record);

class RosoutLog {
 public:
  /// Creates the /rosout writer on `participant`, registers it in `graph` and becomes `logger`'s
  /// sink. All three must outlive this object. Throws like Participant::create_writer.
  RosoutLog(config::Logger& logger, dds::Participant& participant, NodeGraph& graph);
  /// Stops being the logger's sink and removes the writer from the graph.
  ~RosoutLog();
  RosoutLog(const RosoutLog&) = delete;
  RosoutLog& operator=(const RosoutLog&) = delete;

 private:
  config::Logger& logger_;
  NodeGraph& graph_;
  dds::Writer<msg::Log> writer_;
};

}  // namespace vtt::ros2
