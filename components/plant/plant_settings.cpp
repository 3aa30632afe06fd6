#include "plant/plant_settings.hpp"

#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "config/path_parameter.hpp"
#include "core/interval/box.hpp"
#include "node/wire_time.hpp"

namespace vtt::plant_node {

using config::path_parameter;

namespace {

// Durations are capped so that every one converts to int64 nanoseconds (seconds_to_ns) with room
// to add them to a clock reading; 10^6 s is far beyond any run.
constexpr double kMaxSeconds = 1e6;
// A loop period below this would spin a core without doing anything useful.
constexpr double kMinLoopPeriodS = 1e-4;
// The disturbance is redrawn every switch period: far shorter would redraw millions of times
// per pose period (a period of 1e-300 s would hang the process).
constexpr double kMinSwitchPeriodS = 1e-6;
// Far beyond any negative test (25x); keeps the applied bounds finite.
constexpr double kMaxDisturbanceScale = 1e3;
// The spellings each mode parameter accepts (plant::to_string's).
constexpr std::string_view kDisturbanceModes = "none, uniform, bang_bang, worst_case";
constexpr std::string_view kSensorModes = "uniform, corner";

double positive_or(const config::ParameterSet& p, std::string_view name, double fallback,
                   double min = 0.0) {
  if (!p.has(name)) return fallback;
  const double value = p.required_positive(name);
  if (value < min || value > kMaxSeconds) {
    (void)p.required_in_range<double>(name, min, kMaxSeconds);  // throws, at the value's line
  }
  return value;
}

double non_negative_or(const config::ParameterSet& p, std::string_view name, double fallback) {
  if (!p.has(name)) return fallback;
  return p.required_in_range<double>(name, 0.0, kMaxSeconds);
}

/// A mode parameter spelt as its to_string; `choices` lists the accepted spellings.
template <class Mode>
Mode mode_or(const config::ParameterSet& p, std::string_view name, Mode fallback,
             std::optional<Mode> (*named)(std::string_view), std::string_view choices) {
  if (!p.has(name)) return fallback;
  const std::string text = p.required<std::string>(name);
  const std::optional<Mode> mode = named(text);
  if (!mode) {
    p.fail(*p.find(name), "expected one of " + std::string(choices) + ", got \"" + text + "\"");
  }
  return *mode;
}

tracking::CoverDims containment_from(const config::ParameterSet& p) {
  const std::string text = p.optional<std::string>("containment", "pose");
  if (text == "pose") return tracking::CoverDims::kPose;
  if (text == "position") return tracking::CoverDims::kPosition;
  p.fail(*p.find("containment"),
         "expected pose or position (as the tracker's containment), got \"" + text + "\"");
}

std::size_t boxes_or(const config::ParameterSet& p, std::string_view name, std::size_t fallback) {
  if (!p.has(name)) return fallback;
  return static_cast<std::size_t>(p.required_in_range<int>(name, 0, 1'000'000));
}

std::optional<Eigen::Vector3d> initial_state_from(const config::ParameterSet& p) {
  if (!p.has("initial_state")) return std::nullopt;
  const auto v = p.required<std::vector<double>>("initial_state");
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) {
    p.fail(*p.find("initial_state"), "expected 3 finite numbers [x, y, theta]");
  }
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace

PlantSettings plant_settings_from(const config::ParameterSet& p) {
  p.expect_only({"scenario_file",
                 "qos_file",
                 "frame_id",
                 "seed",
                 "initial_state",
                 "pose_period_s",
                 "ground_truth_period_s",
                 "status_period_s",
                 "command_deadline_s",
                 "max_command_horizon_s",
                 "max_command_lead_s",
                 "disturbance_switch_period_s",
                 "disturbance_mode",
                 "applied_disturbance_scale",
                 "sensor_mode",
                 "max_run_time_s",
                 "linger_s",
                 "containment",
                 "tube_check_behind_boxes",
                 "tube_check_ahead_boxes"});
  PlantSettings s;
  s.scenario_file = path_parameter(p, "scenario_file");
  s.qos_file = path_parameter(p, "qos_file");
  s.frame_id = p.optional<std::string>("frame_id", s.frame_id);
  s.seed = p.optional<std::uint64_t>("seed", s.seed);
  s.initial_state = initial_state_from(p);
  if (s.initial_state) s.initial_state_where = p.find("initial_state")->where;
  s.pose_period_s = positive_or(p, "pose_period_s", s.pose_period_s, kMinLoopPeriodS);
  s.ground_truth_period_s =
      positive_or(p, "ground_truth_period_s", s.ground_truth_period_s, kMinLoopPeriodS);
  s.status_period_s = positive_or(p, "status_period_s", s.status_period_s, kMinLoopPeriodS);
  s.command_deadline_s = positive_or(p, "command_deadline_s", s.command_deadline_s);
  s.max_command_horizon_s = positive_or(p, "max_command_horizon_s", s.max_command_horizon_s);
  s.max_command_lead_s = non_negative_or(p, "max_command_lead_s", s.max_command_lead_s);
  s.disturbance_switch_period_s = positive_or(p, "disturbance_switch_period_s",
                                              s.disturbance_switch_period_s, kMinSwitchPeriodS);
  s.disturbance_mode = mode_or(p, "disturbance_mode", s.disturbance_mode,
                               &plant::disturbance_mode_named, kDisturbanceModes);
  if (s.disturbance_mode == plant::DisturbanceMode::kAdversarial) {
    p.fail(*p.find("disturbance_mode"),
           "adversarial needs an adversary before the first tube; worst_case is adversarial "
           "with a random corner until the tube is known");
  }
  s.applied_disturbance_scale =
      p.has("applied_disturbance_scale")
          ? p.required_in_range<double>("applied_disturbance_scale", 0.0, kMaxDisturbanceScale)
          : s.applied_disturbance_scale;
  s.sensor_mode = mode_or(p, "sensor_mode", s.sensor_mode, &plant::sensor_mode_named, kSensorModes);
  s.max_run_time_s = positive_or(p, "max_run_time_s", s.max_run_time_s);
  s.linger_s = non_negative_or(p, "linger_s", s.linger_s);
  s.containment = containment_from(p);
  s.tube_check_behind_boxes = boxes_or(p, "tube_check_behind_boxes", s.tube_check_behind_boxes);
  s.tube_check_ahead_boxes = boxes_or(p, "tube_check_ahead_boxes", s.tube_check_ahead_boxes);
  return s;
}

ControllerSettings controller_settings(const Scenario& scenario, const PlantSettings& settings) {
  ControllerSettings c;
  c.gate.controls = scenario.controls;
  c.gate.max_horizon_ns = node::seconds_to_ns(settings.max_command_horizon_s);
  c.gate.max_lead_ns = node::seconds_to_ns(settings.max_command_lead_s);
  c.disturbance = {scenario.disturbance.dv, scenario.disturbance.du};
  c.applied_disturbance_scale = settings.applied_disturbance_scale;
  // The plant's own check of every command uses the DECLARED bounds (what the tracker's proof
  // assumes), not what the simulation applies.
  c.gate.tube.validator.speed_disturbance = scenario.disturbance.dv;
  c.gate.tube.validator.turn_disturbance = scenario.disturbance.du;
  c.gate.tube.validator.cover.dims = settings.containment;
  c.gate.tube.behind_boxes = settings.tube_check_behind_boxes;
  c.gate.tube.ahead_boxes = settings.tube_check_ahead_boxes;
  c.gate.tube.frame_id = settings.frame_id;
  c.gate.tube.workspace = PlanarBox(scenario.workspace);
  c.gate.tube.obstacles = scenario.obstacles;
  c.disturbance_mode = settings.disturbance_mode;
  c.switch_period_s = settings.disturbance_switch_period_s;
  c.sensor = {scenario.sensor.x, scenario.sensor.y, scenario.sensor.theta};
  c.sensor_mode = settings.sensor_mode;
  c.goal = scenario.goal;
  c.seed = settings.seed;
  if (settings.initial_state) {
    c.x0 = *settings.initial_state;
    if (!contains(scenario.initial, c.x0)) {
      // A ConfigError at the parameter's line, so the main reports file:line like any other.
      std::ostringstream os;
      os << "initial_state (" << c.x0.transpose() << ") is outside the scenario's initial box";
      throw config::ConfigError(settings.initial_state_where, "initial_state", os.str());
    }
  } else {
    // Its own stream (not the disturbance's or the sensor's), so changing one leaves the others.
    std::mt19937_64 engine(settings.seed * 2 + 3);
    for (int i = 0; i < 3; ++i) {
      const Interval& b = scenario.initial(i);
      c.x0[i] = std::uniform_real_distribution<double>(b.lower(), b.upper())(engine);
    }
  }
  return c;
}

std::string plant_parameters_help() {
  return R"(Parameters (ROS 2 parameter file, block /plant; -p name:=value overrides):
  scenario_file                path (required): bounds, disturbance, sensor, start, goal
  qos_file                     path (required): QoS profiles (config/qos/vtt.yaml)
  frame_id                     frame of the published poses (map)
  seed                         disturbance, sensor offsets, initial state (1)
  initial_state                [x, y, theta] true start; default: random in the initial box
  pose_period_s                pose enclosure period (0.02)
  ground_truth_period_s        ground-truth period on the debug topic (0.01)
  status_period_s              /diagnostics period (0.2)
  command_deadline_s           requested deadline on /vtt/cmd; a miss brakes at once (0.08)
  max_command_horizon_s        longer command horizons are refused (0.5)
  max_command_lead_s           commands starting further ahead are refused (0.5)
  disturbance_switch_period_s  the disturbance is redrawn this often (0.005)
  disturbance_mode             none | uniform | bang_bang | worst_case (worst_case): worst_case
                               is always at the bounds, switches after random times in
                               (0, 2 switch periods], and picks the corner that pushes the car
                               away from the centre of its tube box
  applied_disturbance_scale    the car applies the scenario's (declared) disturbance bounds times
                               this (1); above 1 it simulates beyond the declared bounds (warned
                               at start; negative tests), the plant's own check keeps the declared
  sensor_mode                  uniform | corner: where the truth lies in the pose enclosure;
                               corner: exactly on a random corner (corner)
  max_run_time_s               exit 1 if the goal is not reached by then (120), or by twice a
                               longer tube's duration after the tube arrived
  linger_s                     keep publishing after the goal, then exit 0 (0.5)
  containment                  pose | position: what the plant's own check of every command
                               against the tube means by inside (the tracker's value) (pose)
  tube_check_behind_boxes      tube boxes before the robot's own box counted as the tube (8)
  tube_check_ahead_boxes       tube boxes after it counted as the tube (24)
Relative paths in a parameter file are relative to that file's folder.
)";
}

}  // namespace vtt::plant_node
