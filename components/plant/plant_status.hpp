#pragma once
/// The plant's status as diagnostic_msgs/DiagnosticArray (keys: plant_topics.hpp status_key).
#include <cstdint>
#include <string>

#include "dds/messages/standard.hpp"
#include "plant/plant_controller.hpp"

namespace vtt::plant_node {

/// Publication counts the node keeps (the controller does not publish).
struct PublishCounts {
  std::uint64_t poses = 0;
  std::uint64_t ground_truth = 0;
  /// Largest delay of a pose publication after its due time [ns]: how long the process went
  /// without the CPU (the machine's load, not the method).
  std::int64_t max_pose_lateness_ns = 0;
  /// Longest single DDS write [ns] and its topic (a vendor blocking the publisher shows here).
  std::int64_t max_write_ns = 0;
  std::string max_write_topic;
};

/// One DiagnosticStatus named `node_name` (level OK while all is well, WARN after a safe stop or
/// a refusal, message = the controller's state) with every counter, stamped `stamp_ns`.
msg::DiagnosticArray make_plant_status(const PlantController& controller,
                                       const std::string& node_name, const PublishCounts& counts,
                                       std::int64_t stamp_ns, std::int64_t epoch_ns);

}  // namespace vtt::plant_node
