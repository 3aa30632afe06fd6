#include "demo_monitor/node_status.hpp"

#include <cstdlib>

#include "dds/transport/vendor_status.hpp"
#include "node/planner_interface.hpp"
#include "node/plant_interface.hpp"
#include "node/tracker_interface.hpp"

namespace vtt::demo {

namespace {

// "level_2" of "cycles_ending_at.level_2": the level the key counts.
std::string level_of(const std::string& key) { return key.substr(key.find('.') + 1); }

/// "/plant", "/ns/plant": the status name is the node's fully qualified name.
bool names_node(const std::string& status_name, std::string_view node) {
  return status_name.ends_with("/" + std::string(node));
}

std::string_view node_name(NodeRole role) {
  return role == NodeRole::kPlanner ? "planner" : role == NodeRole::kTracker ? "tracker" : "plant";
}

}  // namespace

const msg::DiagnosticStatus* find_status(const RunRecord& record, NodeRole role) {
  const std::string_view node = node_name(role);
  for (const auto& [name, status] : record.status) {
    if (names_node(name, node)) return &status;
  }
  return nullptr;
}

NodeCounters node_counters(const RunRecord& record) {
  namespace k = plant_node::status_key;
  NodeCounters c;
  if (const msg::DiagnosticStatus* p = find_status(record, NodeRole::kPlant)) {
    c.plant_seen = true;
    c.goal_reached = status_value(*p, k::kGoalReached) == "true";
    c.plant_state = status_value(*p, k::kState).value_or("");
    c.commands_received = status_count(*p, k::kReceived);
    c.commands_accepted = status_count(*p, k::kAccepted);
    c.commands_refused = status_count(*p, k::kRefused);
    for (int r = 0; r < plant_node::kRefusalKinds; ++r) {
      const std::string name(plant_node::to_string(static_cast<plant_node::Refusal>(r)));
      c.refused_by_reason.emplace_back(name,
                                       status_count(*p, std::string(k::kRefusedPrefix) + name));
    }
    c.command_deadline_misses = status_count(*p, k::kDeadlineMisses);
    c.safe_stops = status_count(*p, k::kSafeStops);
    c.tracker_lost = status_count(*p, k::kTrackerLost);
    c.max_pose_lateness_ms =
        std::strtod(status_value(*p, k::kMaxPoseLateness).value_or("0").c_str(), nullptr);
    c.disturbance_mode = status_value(*p, k::kDisturbanceMode).value_or("");
    c.applied_disturbance_scale = status_value(*p, k::kAppliedDisturbanceScale).value_or("");
    c.sensor_mode = status_value(*p, k::kSensorMode).value_or("");
  }
  if (const msg::DiagnosticStatus* t = find_status(record, NodeRole::kTracker)) {
    c.tracker_seen = true;
    namespace tk = tracker_node::status_key;
    c.commands_sent = status_count(*t, tk::kCommands);
    c.pose_deadline_misses = status_count(*t, tk::kPoseDeadlineMisses);
    c.model_violations = status_count(*t, tk::kModelViolations);
    for (const msg::KeyValue& kv : t->values) {
      if (kv.key.starts_with(tk::kByLevelPrefix)) {
        c.fallbacks.emplace_back(level_of(kv.key), status_count(*t, kv.key));
      } else if (kv.key.starts_with(tk::kFailuresPrefix)) {
        c.validation_failures.emplace_back(level_of(kv.key), status_count(*t, kv.key));
      }
    }
  }
  if (const msg::DiagnosticStatus* pl = find_status(record, NodeRole::kPlanner)) {
    c.planner_seen = true;
    c.plan_id = status_count(*pl, planner_node::status_key::kPlanId);
  }
  for (const NodeRole role : {NodeRole::kPlanner, NodeRole::kTracker, NodeRole::kPlant}) {
    const msg::DiagnosticStatus* st = find_status(record, role);
    if (st == nullptr) continue;
    if (auto v = status_value(*st, dds::kVendorStatusKey)) {
      c.vendors.emplace_back(node_name(role), *v);
    }
  }
  return c;
}

std::string fallback_text(const NodeCounters& c) {
  std::string s;
  for (const auto& [level, n] : c.fallbacks) {
    if (!s.empty()) s += "/";
    s += std::to_string(n);
  }
  return s;
}

}  // namespace vtt::demo
