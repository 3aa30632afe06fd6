#pragma once
/// The counters a run's summary needs, read from the nodes' statuses on /diagnostics: the one
/// place that knows the status keys of the plant (plant_topics.hpp), the tracker and the planner.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "demo_monitor/run_record.hpp"

namespace vtt::demo {

enum class NodeRole { kPlanner, kTracker, kPlant };

/// The last status of the node with that role: status name "/planner", "/tracker", "/plant" or
/// any name ending in "/planner" etc. (a namespaced node); null if none was received.
const msg::DiagnosticStatus* find_status(const RunRecord& record, NodeRole role);

struct NodeCounters {
  // plant
  bool plant_seen = false;
  bool goal_reached = false;
  std::string plant_state;
  std::uint64_t commands_received = 0;
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_refused = 0;
  std::vector<std::pair<std::string, std::uint64_t>> refused_by_reason;
  std::uint64_t command_deadline_misses = 0;
  std::uint64_t safe_stops = 0;
  std::uint64_t tracker_lost = 0;
  double max_pose_lateness_ms = 0;  ///< the plant's worst pose delay (CPU starvation)
  /// What the simulated car did: its disturbance and sensor modes and the factor on the declared
  /// disturbance bounds it applied ("" / "" / "" when the plant did not say).
  std::string disturbance_mode;
  std::string applied_disturbance_scale;
  std::string sensor_mode;
  // tracker
  bool tracker_seen = false;
  std::uint64_t commands_sent = 0;
  std::uint64_t pose_deadline_misses = 0;
  /// Poses that contradicted the tracker's validated estimate (the declared model broken).
  std::uint64_t model_violations = 0;
  /// Control cycles that ended at each fallback level ("level_0" nominal ... "level_3" safe stop,
  /// "level_4" nothing sent).
  std::vector<std::pair<std::string, std::uint64_t>> fallbacks;
  /// Candidates the validated check rejected, per level.
  std::vector<std::pair<std::string, std::uint64_t>> validation_failures;
  // planner
  bool planner_seen = false;
  std::uint64_t plan_id = 0;
  // all three: (node, DDS implementation) of each node that reported one
  std::vector<std::pair<std::string, std::string>> vendors;
};

NodeCounters node_counters(const RunRecord& record);

/// "1200/3/0/0/0" (cycles per fallback level 0..4), or "" when the tracker has not reported.
std::string fallback_text(const NodeCounters& c);

}  // namespace vtt::demo
