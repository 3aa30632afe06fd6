#pragma once
/// Where the planner node sends its results: DDS in the process (DdsPlanPublisher), a recorder
/// in tests. Keeps PlannerNode free of middleware types.
#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"

namespace vtt::planner_node {

class PlanPublisher {
 public:
  virtual ~PlanPublisher() = default;
  virtual void publish_tube(const msg::Tube& tube) = 0;
  virtual void publish_markers(const msg::MarkerArray& markers) = 0;
  virtual void publish_status(const msg::DiagnosticArray& status) = 0;
};

}  // namespace vtt::planner_node
