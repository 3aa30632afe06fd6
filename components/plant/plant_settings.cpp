#include "plant/plant_settings.hpp"

#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/interval/box.hpp"
#include "plant/ros_time.hpp"

namespace vtt::plant_node {

namespace {

/// A path parameter: relative paths are relative to the folder of the file that set them.
std::string path_parameter(const config::ParameterSet& p, std::string_view name) {
  const config::Parameter* parameter = p.find(name);
  std::string value = p.required<std::string>(name);
  if (value.empty()) p.fail(*parameter, "expected a file path, got an empty string");
  const std::filesystem::path path(value);
  if (path.is_absolute() || parameter->where.file.empty()) return value;
  return (std::filesystem::path(parameter->where.file).parent_path() / path).lexically_normal();
}

double positive_or(const config::ParameterSet& p, std::string_view name, double fallback) {
  return p.has(name) ? p.required_positive(name) : fallback;
}

double non_negative_or(const config::ParameterSet& p, std::string_view name, double fallback) {
  if (!p.has(name)) return fallback;
  return p.required_in_range<double>(name, 0.0, 1e9);
}

plant::DisturbanceMode mode_from(const config::ParameterSet& p) {
  const std::string text = p.optional<std::string>("disturbance_mode", "uniform");
  if (text == "none") return plant::DisturbanceMode::kNone;
  if (text == "uniform") return plant::DisturbanceMode::kUniform;
  if (text == "bang_bang") return plant::DisturbanceMode::kBangBang;
  p.fail(*p.find("disturbance_mode"),
         "expected one of none, uniform, bang_bang, got \"" + text + "\"");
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
  p.expect_only({"scenario_file", "qos_file", "frame_id", "seed", "initial_state", "pose_period_s",
                 "ground_truth_period_s", "status_period_s", "command_deadline_s",
                 "max_command_horizon_s", "max_command_lead_s", "disturbance_switch_period_s",
                 "disturbance_mode", "max_run_time_s", "linger_s"});
  PlantSettings s;
  s.scenario_file = path_parameter(p, "scenario_file");
  s.qos_file = path_parameter(p, "qos_file");
  s.frame_id = p.optional<std::string>("frame_id", s.frame_id);
  s.seed = p.optional<std::uint64_t>("seed", s.seed);
  s.initial_state = initial_state_from(p);
  s.pose_period_s = positive_or(p, "pose_period_s", s.pose_period_s);
  s.ground_truth_period_s = positive_or(p, "ground_truth_period_s", s.ground_truth_period_s);
  s.status_period_s = positive_or(p, "status_period_s", s.status_period_s);
  s.command_deadline_s = positive_or(p, "command_deadline_s", s.command_deadline_s);
  s.max_command_horizon_s = positive_or(p, "max_command_horizon_s", s.max_command_horizon_s);
  s.max_command_lead_s = non_negative_or(p, "max_command_lead_s", s.max_command_lead_s);
  s.disturbance_switch_period_s =
      positive_or(p, "disturbance_switch_period_s", s.disturbance_switch_period_s);
  s.disturbance_mode = mode_from(p);
  s.max_run_time_s = positive_or(p, "max_run_time_s", s.max_run_time_s);
  s.linger_s = non_negative_or(p, "linger_s", s.linger_s);
  return s;
}

ControllerSettings controller_settings(const Scenario& scenario, const PlantSettings& settings) {
  ControllerSettings c;
  c.gate.controls = scenario.controls;
  c.gate.max_horizon_ns = seconds_to_ns(settings.max_command_horizon_s);
  c.gate.max_lead_ns = seconds_to_ns(settings.max_command_lead_s);
  c.disturbance = {scenario.disturbance.dv, scenario.disturbance.du};
  c.disturbance_mode = settings.disturbance_mode;
  c.switch_period_s = settings.disturbance_switch_period_s;
  c.sensor = {scenario.sensor.x, scenario.sensor.y, scenario.sensor.theta};
  c.goal = scenario.goal;
  c.seed = settings.seed;
  if (settings.initial_state) {
    c.x0 = *settings.initial_state;
    if (!contains(scenario.initial, c.x0)) {
      std::ostringstream os;
      os << "initial_state (" << c.x0.transpose() << ") is outside the scenario's initial box";
      throw std::invalid_argument(os.str());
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
  disturbance_mode             none | uniform | bang_bang (uniform)
  max_run_time_s               exit 1 if the goal is not reached by then (120)
  linger_s                     keep publishing after the goal, then exit 0 (0.5)
Relative paths in a parameter file are relative to that file's folder.
)";
}

}  // namespace vtt::plant_node
