#include "planner/dds_plan_publisher.hpp"

#include <utility>

#include "node/planner_interface.hpp"

namespace vtt::planner_node {

using dds::TopicNaming;

// Resolved by the identity rather than the participant: only the identity knows the remaps.
DdsPlanPublisher::DdsPlanPublisher(const dds::ParticipantOptions& options,
                                   const config::NodeIdentity& identity,
                                   const dds::QosProfiles& qos, bool serve_goals, bool read_map)
    : participant_(options),
      graph_(participant_),
      tube_(participant_.create_writer<msg::Tube>(identity.dds_topic(kTubeTopic), qos.at("tube"),
                                                  {}, TopicNaming::kRaw)),
      markers_(participant_.create_writer<msg::MarkerArray>(
          identity.dds_topic(kMarkersTopic), qos.at("markers"), {}, TopicNaming::kRaw)),
      status_(participant_.create_writer<msg::DiagnosticArray>(
          identity.dds_topic(kDiagnosticsTopic), qos.at("status"), {}, TopicNaming::kRaw)) {
  graph_.add(tube_);
  graph_.add(markers_);
  graph_.add(status_);
  if (read_map) {
    map_reader_.emplace(participant_.create_reader<msg::OccupancyGrid>(
        identity.dds_topic(kMapTopic), qos.at("map"),
        [this](const msg::OccupancyGrid& m, const dds::SampleInfo&) {
          const std::lock_guard lock(mutex_);
          map_ = m;
        },
        {}, TopicNaming::kRaw));
    graph_.add(*map_reader_);
  }
  if (!serve_goals) return;
  goal_reader_.emplace(participant_.create_reader<msg::PoseStamped>(
      identity.dds_topic(kGoalTopic), qos.at("goal"),
      [this](const msg::PoseStamped& g, const dds::SampleInfo&) {
        const std::lock_guard lock(mutex_);
        goal_ = g;
      },
      {}, TopicNaming::kRaw));
  pose_reader_.emplace(participant_.create_reader<msg::StateEnclosure>(
      identity.dds_topic(kPoseTopic), qos.at("pose"),
      [this](const msg::StateEnclosure& p, const dds::SampleInfo&) {
        const std::lock_guard lock(mutex_);
        pose_ = p;
      },
      {}, TopicNaming::kRaw));
  graph_.add(*goal_reader_);
  graph_.add(*pose_reader_);
}

std::optional<msg::PoseStamped> DdsPlanPublisher::take_goal() {
  const std::lock_guard lock(mutex_);
  return std::exchange(goal_, std::nullopt);
}

std::optional<msg::OccupancyGrid> DdsPlanPublisher::take_map() {
  const std::lock_guard lock(mutex_);
  return std::exchange(map_, std::nullopt);
}

std::optional<msg::StateEnclosure> DdsPlanPublisher::latest_pose() {
  const std::lock_guard lock(mutex_);
  return pose_;
}

}  // namespace vtt::planner_node
