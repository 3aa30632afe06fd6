#include "demo_monitor/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>

#include "demo_monitor/node_status.hpp"
#include "demo_monitor/tube_containment.hpp"

namespace vtt::demo {

namespace {

void check_truth(const RunRecord& record, RunSummary& s) {
  s.truth_samples = record.truth.size();
  for (std::size_t i = 1; i < record.truth.size(); ++i) {
    const double gap =
        static_cast<double>(record.truth[i].stamp_ns - record.truth[i - 1].stamp_ns) * 1e-9;
    s.max_truth_gap_s = std::max(s.max_truth_gap_s, gap);
  }
  if (!record.tube || record.truth.empty()) return;
  TubeContainment tube(*record.tube);
  const std::int64_t t0 = record.truth.front().stamp_ns;
  for (const TruthSample& x : record.truth) {
    const Containment c = tube.locate(x.x, x.y, x.theta);
    if (!c.box) {
      if (s.truth_outside++ == 0) s.first_outside_s = static_cast<double>(x.stamp_ns - t0) * 1e-9;
    } else {
      s.min_margin_m = std::min(s.min_margin_m.value_or(c.margin_m), c.margin_m);
    }
  }
  s.always_inside_tube = s.started && s.truth_outside == 0;
}

void json_string(std::ostringstream& os, const std::string& text) {
  os << '"';
  for (const char ch : text) {
    if (ch == '"' || ch == '\\') {
      os << '\\' << ch;
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      os << "\\u00"
         << "0123456789abcdef"[(ch >> 4) & 0xf] << "0123456789abcdef"[ch & 0xf];
    } else {
      os << ch;
    }
  }
  os << '"';
}

/// A number, or null when there is none.
template <class Number>
void json_number(std::ostringstream& os, const std::optional<Number>& x) {
  if (x) {
    os << *x;
  } else {
    os << "null";
  }
}

/// An object of string values, keys in the order given.
void json_strings(std::ostringstream& os,
                  const std::vector<std::pair<std::string, std::string>>& fields) {
  os << '{';
  for (std::size_t i = 0; i < fields.size(); ++i) {
    os << (i > 0 ? ", " : "");
    json_string(os, fields[i].first);
    os << ": ";
    json_string(os, fields[i].second);
  }
  os << '}';
}

/// `,\n  "key": "text"`: the next field of the summary object.
void json_field(std::ostringstream& os, const std::string& key, const std::string& text) {
  os << ",\n  ";
  json_string(os, key);
  os << ": ";
  json_string(os, text);
}

void json_counts(std::ostringstream& os,
                 const std::vector<std::pair<std::string, std::uint64_t>>& counts) {
  os << '{';
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (i > 0) os << ", ";
    json_string(os, counts[i].first);
    os << ": " << counts[i].second;
  }
  os << '}';
}

}  // namespace

RunSummary summarize(const RunRecord& record) {
  RunSummary s;
  s.started = record.tube.has_value() && record.first_motion_ns != 0;
  check_truth(record, s);
  s.tubes_received = record.tubes_received;
  if (record.tube) {
    s.tube_boxes = record.tube->boxes.size();
    s.plan_id = record.tube->plan_id;
  }
  const NodeCounters c = node_counters(record);
  s.goal_reached = c.goal_reached;
  s.commands_sent = c.commands_sent;
  s.commands_seen = record.commands_seen;
  s.commands_received = c.commands_received;
  s.commands_accepted = c.commands_accepted;
  s.commands_refused = c.commands_refused;
  s.refused_by_reason = c.refused_by_reason;
  s.command_deadline_misses = c.command_deadline_misses;
  s.pose_deadline_misses = c.pose_deadline_misses;
  s.safe_stops = c.safe_stops;
  s.plant_max_pose_lateness_ms = c.max_pose_lateness_ms;
  s.fallbacks = c.fallbacks;
  s.validation_failures = c.validation_failures;
  s.disturbance_mode = c.disturbance_mode;
  s.applied_disturbance_scale = c.applied_disturbance_scale;
  s.sensor_mode = c.sensor_mode;
  s.model_violations = c.model_violations;
  s.vendors = c.vendors;
  if (record.first_motion_ns != 0) {
    s.duration_s = static_cast<double>(record.last_truth_ns - record.first_motion_ns) * 1e-9;
  }
  return s;
}

namespace {

/// The plant simulated beyond the declared disturbance bounds.
bool beyond_bounds(const RunSummary& s) {
  return std::strtod(s.applied_disturbance_scale.c_str(), nullptr) > 1.0;
}

}  // namespace

bool RunSummary::assumption_violated() const {
  return model_violations > 0 || beyond_bounds(*this);
}

std::string to_json(const RunSummary& s) {
  std::ostringstream os;
  os.precision(6);
  os << "{\n  \"success\": " << (s.success() ? "true" : "false")
     << ",\n  \"assumption_violated\": " << (s.assumption_violated() ? "true" : "false")
     << ",\n  \"model_violations\": " << s.model_violations
     << ",\n  \"goal_reached\": " << (s.goal_reached ? "true" : "false")
     << ",\n  \"started\": " << (s.started ? "true" : "false")
     << ",\n  \"always_inside_tube\": " << (s.always_inside_tube ? "true" : "false")
     << ",\n  \"truth_samples\": " << s.truth_samples
     << ",\n  \"truth_outside\": " << s.truth_outside << ",\n  \"first_outside_s\": ";
  json_number(os, s.first_outside_s);
  os << ",\n  \"min_margin_m\": ";
  json_number(os, s.min_margin_m);
  os << ",\n  \"max_truth_gap_s\": " << s.max_truth_gap_s << ",\n  \"tube_boxes\": " << s.tube_boxes
     << ",\n  \"plan_id\": " << s.plan_id << ",\n  \"commands_sent\": " << s.commands_sent
     << ",\n  \"commands_seen\": " << s.commands_seen
     << ",\n  \"commands_received\": " << s.commands_received
     << ",\n  \"commands_accepted\": " << s.commands_accepted
     << ",\n  \"commands_refused\": " << s.commands_refused << ",\n  \"refused_by_reason\": ";
  json_counts(os, s.refused_by_reason);
  os << ",\n  \"command_deadline_misses\": " << s.command_deadline_misses
     << ",\n  \"pose_deadline_misses\": " << s.pose_deadline_misses
     << ",\n  \"deadline_misses\": " << s.command_deadline_misses + s.pose_deadline_misses
     << ",\n  \"safe_stops\": " << s.safe_stops
     << ",\n  \"plant_max_pose_lateness_ms\": " << s.plant_max_pose_lateness_ms
     << ",\n  \"fallbacks_per_level\": ";
  json_counts(os, s.fallbacks);
  os << ",\n  \"validation_failures_per_level\": ";
  json_counts(os, s.validation_failures);
  os << ",\n  \"duration_s\": " << s.duration_s << ",\n  \"wall_time_s\": " << s.wall_time_s
     << ",\n  \"launcher_exit\": ";
  json_number(os, s.launcher_exit);
  json_field(os, "launch", s.launch);
  os << ",\n  \"vendors\": ";
  json_strings(os, s.vendors);
  os << ",\n  \"node_failures\": [";
  for (std::size_t i = 0; i < s.node_failures.size(); ++i) {
    const NodeFailure& f = s.node_failures[i];
    os << (i > 0 ? ", " : "");
    json_strings(os, {{"node", f.node}, {"how", f.how}, {"last_line", f.last_line}});
  }
  os << "]";
  json_field(os, "disturbance_mode", s.disturbance_mode);
  // A string: the plant's decimal text as it reported it ("" when it did not say).
  json_field(os, "applied_disturbance_scale", s.applied_disturbance_scale);
  json_field(os, "sensor_mode", s.sensor_mode);
  os << "\n}\n";
  return os.str();
}

std::string to_text(const RunSummary& s) {
  std::ostringstream os;
  os.precision(3);
  os << (s.success() ? "SUCCESS" : "FAILURE") << ": ";
  if (!s.started) {
    os << "not started: "
       << (s.tubes_received == 0 ? "no tube was received" : "the robot never moved") << "\n";
  } else {
    os << "goal " << (s.goal_reached ? "reached" : "NOT reached") << "; true state "
       << (s.always_inside_tube ? "inside the tube on every sample" : "NOT always inside the tube")
       << " (" << s.truth_samples - s.truth_outside << "/" << s.truth_samples
       << " ground-truth samples inside";
    if (s.min_margin_m) os << ", smallest margin " << *s.min_margin_m << " m";
    if (s.first_outside_s) os << "; first outside at " << *s.first_outside_s << " s";
    os << ")\n";
  }
  for (const NodeFailure& f : s.node_failures) {
    os << "  NODE FAILED: " << f.node << " (" << f.how << ")"
       << (f.last_line.empty() ? std::string() : ": " + f.last_line) << "\n";
  }
  if (s.assumption_violated()) {
    os << "  ASSUMPTION VIOLATED: the run is outside what the proof assumes (";
    if (s.model_violations > 0)
      os << s.model_violations << " model violation(s) seen by the tracker";
    if (s.model_violations > 0 && beyond_bounds(s)) os << "; ";
    if (beyond_bounds(s)) {
      os << "the plant simulated " << s.applied_disturbance_scale << "x the declared disturbance";
    }
    os << ")\n";
  }
  if (s.tubes_received == 0) {
    os << "  tube: none; wall time " << s.wall_time_s << " s\n";
  } else {
    os << "  tube: " << s.tube_boxes << " boxes, plan " << s.plan_id << "; robot time "
       << s.duration_s << " s, wall time " << s.wall_time_s << " s\n";
  }
  os << "  commands: sent " << s.commands_sent << ", accepted " << s.commands_accepted
     << ", refused " << s.commands_refused;
  for (const auto& [reason, n] : s.refused_by_reason) {
    if (n > 0) os << " " << reason << "=" << n;
  }
  os << "\n  deadline misses: command " << s.command_deadline_misses << ", pose "
     << s.pose_deadline_misses << "; safe stops " << s.safe_stops
     << "; worst pose delay in the plant " << s.plant_max_pose_lateness_ms
     << " ms\n  fallbacks per level:";
  if (s.fallbacks.empty()) os << " (no tracker status)";
  for (const auto& [level, n] : s.fallbacks) os << " " << level << "=" << n;
  if (!s.validation_failures.empty()) os << "\n  validation failures per level:";
  for (const auto& [level, n] : s.validation_failures) os << " " << level << "=" << n;
  if (s.disturbance_mode.empty()) {
    os << "\n  plant: no status received";
  } else {
    os << "\n  plant: disturbance " << s.disturbance_mode << " x" << s.applied_disturbance_scale
       << " the declared bounds, sensor " << s.sensor_mode;
  }
  os << "\n  launcher ";
  if (s.launcher_exit) {
    os << "exit status " << *s.launcher_exit;
  } else {
    os << "not run by the demo";
  }
  os << (s.launch.empty() ? "" : "; ") << s.launch;
  if (!s.vendors.empty()) os << " (";
  for (std::size_t i = 0; i < s.vendors.size(); ++i) {
    os << (i > 0 ? " " : "") << s.vendors[i].first << "=" << s.vendors[i].second;
  }
  os << (s.vendors.empty() ? "" : ")") << "\n";
  return os.str();
}

}  // namespace vtt::demo
