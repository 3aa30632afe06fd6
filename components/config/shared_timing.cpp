#include "config/shared_timing.hpp"

#include <utility>

#include "config/parameter_table.hpp"
#include "config/share_dir.hpp"

namespace vtt::config {

namespace {

TimingValue value_of(const ParameterSet& p, std::string_view name, double fallback) {
  const Parameter* parameter = p.find(name);
  if (parameter == nullptr) return {fallback, "default"};
  const SourceLocation& at = parameter->where;
  return {p.required<double>(name),
          at.line > 0 ? at.file + ":" + std::to_string(at.line) : at.file};
}

std::string said(const char* node, const char* name, const TimingValue& v) {
  return std::string("the ") + node + "'s " + name + " " + shown_number(v.value) + " (" + v.where +
         ")";
}

}  // namespace

std::string shipped_timing_file() { return share_dir() + "/config/timing.yaml"; }

RobotTiming robot_timing(std::string ros_namespace, const ParameterSet& tracker,
                         const ParameterSet& plant) {
  const SharedTiming d;
  RobotTiming t;
  t.ros_namespace = std::move(ros_namespace);
  t.tracker_pose_period = value_of(tracker, "pose_period_s", d.pose_period_s);
  t.tracker_pose_deadline = value_of(tracker, "pose_deadline_s", 2.0 * t.tracker_pose_period.value);
  if (t.tracker_pose_deadline.where == "default")
    t.tracker_pose_deadline.where = "2 x pose_period_s";
  t.tracker_control_period = value_of(tracker, "control_period_s", d.control_period_s);
  t.plant_pose_period = value_of(plant, "pose_period_s", d.pose_period_s);
  t.plant_command_deadline = value_of(plant, "command_deadline_s", d.command_deadline_s);
  return t;
}

std::vector<std::string> shared_timing_problems(const RobotTiming& t) {
  std::vector<std::string> problems;
  const std::string in = " in namespace " + t.ros_namespace;
  if (t.tracker_pose_period.value != t.plant_pose_period.value) {
    problems.push_back(said("tracker", "pose_period_s", t.tracker_pose_period) + " differs from " +
                       said("plant", "pose_period_s", t.plant_pose_period) + in +
                       ": the tracker's proof assumes the plant's pose period");
  }
  if (t.tracker_pose_deadline.value < t.plant_pose_period.value) {
    problems.push_back(said("tracker", "pose_deadline_s", t.tracker_pose_deadline) +
                       " is shorter than " + said("plant", "pose_period_s", t.plant_pose_period) +
                       in + ": the pose QoS cannot match (a deadline shorter than the period)");
  }
  if (t.tracker_control_period.value > t.plant_command_deadline.value) {
    problems.push_back(said("tracker", "control_period_s", t.tracker_control_period) + " exceeds " +
                       said("plant", "command_deadline_s", t.plant_command_deadline) + in +
                       ": the command QoS cannot match and the plant would brake between "
                       "commands");
  }
  return problems;
}

}  // namespace vtt::config
