#include "planner/dds_plan_publisher.hpp"

#include "planner/planner_topics.hpp"

namespace vtt::planner_node {

DdsPlanPublisher::DdsPlanPublisher(const dds::ParticipantOptions& options,
                                   const dds::QosProfiles& qos)
    : participant_(options),
      graph_(participant_),
      tube_(participant_.create_writer<msg::Tube>(kTubeTopic, qos.at("tube"))),
      markers_(participant_.create_writer<msg::MarkerArray>(kMarkersTopic, qos.at("markers"))),
      status_(
          participant_.create_writer<msg::DiagnosticArray>(kDiagnosticsTopic, qos.at("status"))) {
  graph_.add(tube_);
  graph_.add(markers_);
  graph_.add(status_);
}

}  // namespace vtt::planner_node
