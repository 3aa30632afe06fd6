#include "tracker/node_settings.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/path_parameter.hpp"

namespace vtt::tracker_node {

using config::path_parameter;

namespace {

// Durations and lengths are capped at a value far beyond any run, so none overflows when the loop
// converts it to nanoseconds or adds it to a clock reading.
constexpr double kMaxValue = 1e6;

double positive_or(const config::ParameterSet& p, std::string_view name, double fallback) {
  if (!p.has(name)) return fallback;
  const double value = p.required_positive(name);
  if (value > kMaxValue) (void)p.required_in_range<double>(name, 0.0, kMaxValue);  // throws
  return value;
}

// The tracker's own rules (tracking::check_tracker_settings) name the field that breaks them;
// report the error at that parameter's line, or, when it kept its default, at the parameter set
// that conflicts with it (the defaults are consistent, so one of these is set).
[[noreturn]] void fail_tracker_rule(const config::ParameterSet& p, const std::string& problem) {
  constexpr const char* kNames[] = {"shorter_horizons_s",
                                    "stop_horizon_s",
                                    "horizon_s",
                                    "control_period_s",
                                    "replan_distance_m",
                                    "k0",
                                    "k1"};
  for (const char* name : kNames) {
    if (problem.find(std::string(": ") + name) != std::string::npos && p.has(name)) {
      p.fail(*p.find(name), problem);
    }
  }
  for (const char* name : kNames) {
    if (p.has(name)) p.fail(*p.find(name), problem);
  }
  throw config::ConfigError({p.origin(), 0, 0}, "", problem);
}

void read_tracker(const config::ParameterSet& p, tracking::TrackerSettings& t) {
  t.control_period_s = positive_or(p, "control_period_s", t.control_period_s);
  t.horizon_s = positive_or(p, "horizon_s", t.horizon_s);
  if (p.has("shorter_horizons_s")) {
    t.shorter_horizons_s = p.required<std::vector<double>>("shorter_horizons_s");
  }
  t.stop_horizon_s = positive_or(p, "stop_horizon_s", t.stop_horizon_s);
  t.feedback.k0 = p.optional<double>("k0", t.feedback.k0);
  t.feedback.k1 = p.optional<double>("k1", t.feedback.k1);
  for (const char* gain : {"k0", "k1"}) {
    const double value = gain[1] == '0' ? t.feedback.k0 : t.feedback.k1;
    if (p.has(gain) && !(value > 0.0)) {
      p.fail(*p.find(gain), "must be > 0 (s^2 + k1 s + k0 is Hurwitz iff k0 > 0 and k1 > 0), got " +
                                std::to_string(value));
    }
  }
  t.reference.lookahead_distance_m =
      positive_or(p, "lookahead_distance_m", t.reference.lookahead_distance_m);
  if (p.has("max_lookahead_boxes")) {
    t.reference.max_lookahead_boxes = static_cast<std::size_t>(
        p.required_in_range<std::int64_t>("max_lookahead_boxes", 1, 1'000'000));
  }
  t.reference.max_reference_speed =
      positive_or(p, "max_reference_speed", t.reference.max_reference_speed);
  t.replan_distance_m = positive_or(p, "replan_distance_m", t.replan_distance_m);
  t.validator.integrator.fixed_step =
      positive_or(p, "integration_step_s", t.validator.integrator.fixed_step);
  // The integrator's own limits (IntegratorSettings): checked here, at the line, rather than
  // when the first command is validated.
  if (p.has("taylor_order")) {
    t.validator.integrator.taylor_order = p.required_in_range<int>("taylor_order", 1, 40);
  }
  if (p.has("tm_order")) {
    t.validator.integrator.tm_order = p.required_in_range<int>("tm_order", 1, 8);
  }
  if (p.has("containment")) {
    const std::string c = p.required<std::string>("containment");
    if (c == "pose") {
      t.validator.cover.dims = tracking::CoverDims::kPose;
    } else if (c == "position") {
      t.validator.cover.dims = tracking::CoverDims::kPosition;
    } else {
      p.fail(*p.find("containment"), "expected pose or position, got \"" + c + "\"");
    }
  }
  // The process cannot know whether the plant refused a command (late arrival): always.
  t.uncertain_prefix = true;
  // After a restart the plant may still run the earlier instance's last command.
  t.unknown_command_s =
      p.has("restart_unknown_command_s")
          ? p.required_in_range<double>("restart_unknown_command_s", 0.0, kMaxValue)
          : 1.0;
}

}  // namespace

NodeSettings node_settings_from(const config::ParameterSet& p) {
  p.expect_only({"scenario_file",
                 "qos_file",
                 "frame_id",
                 "pose_period_s",
                 "pose_deadline_s",
                 "pose_timeout_s",
                 "min_lead_s",
                 "status_period_s",
                 "max_run_time_s",
                 "control_period_s",
                 "horizon_s",
                 "shorter_horizons_s",
                 "stop_horizon_s",
                 "k0",
                 "k1",
                 "lookahead_distance_m",
                 "max_lookahead_boxes",
                 "max_reference_speed",
                 "replan_distance_m",
                 "integration_step_s",
                 "taylor_order",
                 "tm_order",
                 "containment",
                 "restart_unknown_command_s"});
  NodeSettings s;
  s.scenario_file = path_parameter(p, "scenario_file");
  s.qos_file = path_parameter(p, "qos_file");
  s.frame_id = p.optional<std::string>("frame_id", s.frame_id);
  s.pose_period_s = positive_or(p, "pose_period_s", s.pose_period_s);
  s.pose_deadline_s = positive_or(p, "pose_deadline_s", 2.0 * s.pose_period_s);
  if (p.has("pose_deadline_s") && s.pose_deadline_s < s.pose_period_s) {
    p.fail(*p.find("pose_deadline_s"), "must be >= pose_period_s (" +
                                           std::to_string(s.pose_period_s) +
                                           ": a shorter deadline is missed on every pose), got " +
                                           std::to_string(s.pose_deadline_s));
  }
  s.pose_timeout_s = positive_or(p, "pose_timeout_s", s.pose_timeout_s);
  s.min_lead_s = positive_or(p, "min_lead_s", s.min_lead_s);
  s.status_period_s = positive_or(p, "status_period_s", s.status_period_s);
  s.max_run_time_s = p.has("max_run_time_s")
                         ? p.required_in_range<double>("max_run_time_s", 0.0, 1e9)
                         : s.max_run_time_s;
  read_tracker(p, s.tracker);
  try {
    tracking::check_tracker_settings(s.tracker);
  } catch (const std::invalid_argument& e) {
    fail_tracker_rule(p, e.what());
  }
  return s;
}

std::string tracker_parameters_help() {
  return R"(Parameters (ROS 2 parameter file, block /tracker; -p name:=value overrides):
  scenario_file          path (required): control and disturbance bounds
  qos_file               path (required): QoS profiles (config/qos/vtt.yaml)
  frame_id               frame of the markers (map)
  pose_period_s          the plant's pose period (0.02)
  pose_deadline_s        requested deadline on /vtt/pose, >= pose_period_s (2 x pose_period_s)
  pose_timeout_s         no pose for this long: stop commanding and say so (0.1)
  min_lead_s             a command never starts earlier than now + this (0.002)
  status_period_s        /diagnostics period (0.2)
  max_run_time_s         exit after this long (0: until SIGINT/SIGTERM)
  control_period_s       a command starts this long after its pose; offered deadline (0.02)
  horizon_s              validity of a command; the plant brakes after it (0.1)
  shorter_horizons_s     fallback level 1 horizons ([0.06, 0.04])
  stop_horizon_s         horizon of the safe stop command (0.04)
  k0, k1                 gains of s^2 + k1 s + k0 (Hurwitz: both > 0) (4, 4)
  lookahead_distance_m   spline endpoint at least this far ahead (0.3)
  max_lookahead_boxes    at most this many boxes ahead (12)
  max_reference_speed    cap on the reference speed [m/s] (0.6)
  replan_distance_m      re-plan the spline beyond this tracking error (0.06)
  integration_step_s     validated integration step (0.02)
  taylor_order, tm_order orders of the validated integrator (5, 2)
  containment            pose (x, y, theta in the tube) or position (x, y only) (pose)
  restart_unknown_command_s  for this long after its first pose the tracker assumes that any
                         command the plant accepts may be in force (an earlier instance's); must
                         cover the plant's max_command_lead_s + max_command_horizon_s (1.0)
Relative paths in a parameter file are relative to that file's folder.
)";
}

}  // namespace vtt::tracker_node
