#include "plant/plant_settings.hpp"

#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "config/parameter_table.hpp"
#include "core/interval/box.hpp"
#include "node/wire_time.hpp"

namespace vtt::plant_node {

namespace {

using S = PlantSettings;
using Table = config::ParameterTable<S>;
using config::between;
using config::positive_up_to;

// Durations are capped so that every one converts to int64 nanoseconds (seconds_to_ns) with room
// to add them to a clock reading; 10^6 s is far beyond any run.
constexpr double kMaxSeconds = 1e6;
// A loop period below this would spin a core without doing anything useful.
constexpr config::Range kLoopPeriod = positive_up_to(kMaxSeconds, 1e-4);
// The disturbance is redrawn every switch period: far shorter would redraw millions of times
// per pose period (a period of 1e-300 s hung the process).
constexpr config::Range kSwitchPeriod = positive_up_to(kMaxSeconds, 1e-6);
// Far beyond any negative test (25x); keeps the applied bounds finite.
constexpr double kMaxDisturbanceScale = 1e3;

// [x, y, theta], and where it was set: a start outside the scenario's initial box is reported
// there once the scenario is read (controller_settings).
Table::Entry initial_state() {
  return {"initial_state", "[x, y, theta] true start; default: random in the initial box",
          [](const S&) { return std::string(); },
          [](const config::ParameterSet& p, S& s) {
            const auto v = p.required<std::vector<double>>("initial_state");
            if (v.size() != 3) p.fail(*p.find("initial_state"), "expected 3 numbers [x, y, theta]");
            s.initial_state = Eigen::Vector3d(v[0], v[1], v[2]);
            s.initial_state_where = p.find("initial_state")->where;
          }};
}

// The tracker answers each pose with one command: a deadline on /vtt/cmd shorter than the pose
// period is missed on every pose (the plant's side of the shared timing; the tracker checks
// its side).
std::string deadline_rule(const S& s) {
  if (s.command_deadline_s >= s.pose_period_s) return "";
  return "must be >= pose_period_s (" + config::shown_number(s.pose_period_s) +
         ": one command comes per pose), got " + config::shown_number(s.command_deadline_s);
}

const Table& table() {
  static const Table kTable(
      "/plant",
      {Table::path("scenario_file", &S::scenario_file, "bounds, disturbance, sensor, start, goal"),
       Table::path("qos_file", &S::qos_file, "QoS profiles (config/qos/vtt.yaml)"),
       Table::value("frame_id", &S::frame_id, "frame of the published poses"),
       Table::value("seed", &S::seed, "disturbance, sensor offsets, initial state"),
       initial_state(),
       Table::number("pose_period_s", &S::pose_period_s, kLoopPeriod, "s", "pose enclosure period"),
       Table::number("ground_truth_period_s", &S::ground_truth_period_s, kLoopPeriod, "s",
                     "ground-truth period on the debug topic"),
       Table::number("status_period_s", &S::status_period_s, kLoopPeriod, "s",
                     "/diagnostics period"),
       Table::number("command_deadline_s", &S::command_deadline_s, positive_up_to(kMaxSeconds), "s",
                     "requested deadline on /vtt/cmd, >= pose_period_s; a miss brakes at once"),
       Table::number("max_command_horizon_s", &S::max_command_horizon_s,
                     positive_up_to(kMaxSeconds), "s", "longer command horizons are refused"),
       Table::number("max_command_lead_s", &S::max_command_lead_s, between(0, kMaxSeconds), "s",
                     "commands starting further ahead are refused"),
       Table::number("disturbance_switch_period_s", &S::disturbance_switch_period_s, kSwitchPeriod,
                     "s", "the disturbance is redrawn this often"),
       Table::choice("disturbance_mode", &S::disturbance_mode,
                     {{"none", plant::DisturbanceMode::kNone},
                      {"uniform", plant::DisturbanceMode::kUniform},
                      {"bang_bang", plant::DisturbanceMode::kBangBang},
                      {"worst_case", plant::DisturbanceMode::kWorstCase}},
                     "worst_case is always at the bounds,\n"
                     "switches after random times in (0, 2 switch periods], and picks the corner\n"
                     "that pushes the car away from the centre of its tube box (adversarial is\n"
                     "not accepted: it needs an adversary before the first tube)"),
       Table::number("applied_disturbance_scale", &S::applied_disturbance_scale,
                     between(0, kMaxDisturbanceScale), "",
                     "the car applies the scenario's (declared) disturbance bounds\n"
                     "times this; above 1 it simulates beyond the declared bounds (warned at\n"
                     "start; negative tests), the plant's own check keeps the declared"),
       Table::choice(
           "sensor_mode", &S::sensor_mode,
           {{"uniform", plant::SensorMode::kUniform}, {"corner", plant::SensorMode::kCorner}},
           "where the truth lies in the pose enclosure;\n"
           "corner: exactly on a random corner"),
       Table::number("max_run_time_s", &S::max_run_time_s, positive_up_to(kMaxSeconds), "s",
                     "exit 1 if the goal is not reached by then, or by twice a\n"
                     "longer tube's duration after the tube arrived"),
       Table::choice("after_goal", &S::after_goal,
                     {{"exit", S::AfterGoal::kExit}, {"wait", S::AfterGoal::kWait}},
                     "at the goal: exit 0, or wait for the next tube and take its goal\n"
                     "(goal to goal; then only SIGINT/SIGTERM end the run)"),
       Table::number("linger_s", &S::linger_s, between(0, kMaxSeconds), "s",
                     "keep publishing after the goal, then exit 0"),
       Table::choice(
           "containment", &S::containment,
           {{"pose", tracking::CoverDims::kPose}, {"position", tracking::CoverDims::kPosition}},
           "what the plant's own check of every command against the\n"
           "tube means by inside (the tracker's value)"),
       Table::number("tube_check_behind_boxes", &S::tube_check_behind_boxes, between(0, 1'000'000),
                     "", "tube boxes before the robot's own box counted as the tube"),
       Table::number("tube_check_ahead_boxes", &S::tube_check_ahead_boxes, between(0, 1'000'000),
                     "", "tube boxes after it counted as the tube")},
      {{{"command_deadline_s", "pose_period_s"}, &deadline_rule}});
  return kTable;
}

}  // namespace

PlantSettings plant_settings_from(const config::ParameterSet& p) { return table().read(p); }

ControllerSettings controller_settings(const Scenario& scenario, const PlantSettings& settings) {
  ControllerSettings c;
  c.gate.controls = scenario.controls;
  c.gate.max_horizon_ns = node::seconds_to_ns(settings.max_command_horizon_s);
  c.gate.max_lead_ns = node::seconds_to_ns(settings.max_command_lead_s);
  c.disturbance = scenario.disturbance;
  c.applied_disturbance_scale = settings.applied_disturbance_scale;
  // The plant's own check of every command uses the DECLARED bounds (what the tracker's proof
  // assumes), not what the simulation applies.
  c.gate.tube.validator.disturbance = scenario.disturbance;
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
  c.goal_from_tube = settings.after_goal == PlantSettings::AfterGoal::kWait;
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

std::string plant_parameters_help() { return table().help(); }

}  // namespace vtt::plant_node
