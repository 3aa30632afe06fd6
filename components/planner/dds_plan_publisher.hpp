#pragma once
/// PlanPublisher over the vendor-neutral DDS transport: vtt/tube with QoS profile "tube"
/// (reliable, transient local, depth 1), vtt/planner/markers with "markers", /diagnostics with
/// "status" (config/qos/vtt.yaml), each name resolved by the node's identity (namespace and
/// remaps: /vtt/tube in the default namespace, /robot1/vtt/tube under -r __ns:=/robot1). The
/// participant's ros_discovery_info lists the node and these writers, so `ros2 node info /planner`
/// shows its publishers.
#include <mutex>
#include <optional>

#include "config/node_identity.hpp"
#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "dds/transport/vendor_status.hpp"
#include "planner/goal_inbox.hpp"
#include "planner/plan_publisher.hpp"
#include "ros2/graph/node_graph.hpp"

namespace vtt::planner_node {

class DdsPlanPublisher final : public PlanPublisher, public GoalInbox {
 public:
  /// Creates the participant and the writers, their topics resolved by `identity` (which should
  /// name the same node as `options`); with `serve_goals` also the readers of goal_pose
  /// (geometry_msgs/PoseStamped, QoS "goal": /goal_pose in the default namespace, as rviz
  /// publishes it) and of vtt/pose (the robot's enclosure, QoS "pose"); with `read_map` the
  /// reader of map (nav_msgs/OccupancyGrid, QoS "map": /map, as nav2_map_server). Throws
  /// std::runtime_error when DDS refuses, std::out_of_range when a QoS profile is missing.
  DdsPlanPublisher(const dds::ParticipantOptions& options, const config::NodeIdentity& identity,
                   const dds::QosProfiles& qos, bool serve_goals = false, bool read_map = false);

  std::optional<msg::PoseStamped> take_goal() override;
  std::optional<msg::StateEnclosure> latest_pose() override;
  std::optional<msg::OccupancyGrid> take_map() override;

  void publish_tube(const msg::Tube& tube) override { tube_.write(tube); }
  void publish_markers(const msg::MarkerArray& markers) override { markers_.write(markers); }
  void publish_status(const msg::DiagnosticArray& status) override {
    status_.write(dds::with_vendor(status, participant_.vendor()));
  }

  /// Readers matched on the tube topic (for logs).
  int tube_readers() const { return tube_.matched_count(); }

  /// The node's participant and graph, for endpoints made outside the class (its /rosout writer,
  /// ros2/graph/rosout_log.hpp).
  dds::Participant& participant() { return participant_; }
  ros2::NodeGraph& graph() { return graph_; }

 private:
  dds::Participant participant_;
  ros2::NodeGraph graph_;
  dds::Writer<msg::Tube> tube_;
  dds::Writer<msg::MarkerArray> markers_;
  dds::Writer<msg::DiagnosticArray> status_;
  std::mutex mutex_;  // guards goal_ and pose_, written by the readers' callbacks
  std::optional<msg::PoseStamped> goal_;
  std::optional<msg::StateEnclosure> pose_;
  std::optional<msg::OccupancyGrid> map_;
  std::optional<dds::Reader<msg::OccupancyGrid>> map_reader_;
  std::optional<dds::Reader<msg::PoseStamped>> goal_reader_;
  std::optional<dds::Reader<msg::StateEnclosure>> pose_reader_;
};

}  // namespace vtt::planner_node
