#include "planner/dds_plan_publisher.hpp"

#include "node/planner_interface.hpp"

namespace vtt::planner_node {

using dds::TopicNaming;

// Resolved by the identity rather than the participant: only the identity knows the remaps.
DdsPlanPublisher::DdsPlanPublisher(const dds::ParticipantOptions& options,
                                   const config::NodeIdentity& identity,
                                   const dds::QosProfiles& qos)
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
}

}  // namespace vtt::planner_node
