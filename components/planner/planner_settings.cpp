#include "planner/planner_settings.hpp"

#include "config/path_parameter.hpp"

namespace vtt::planner_node {

using config::path_parameter;

PlannerSettings planner_settings_from(const config::ParameterSet& p) {
  p.expect_only({"scenario_file", "qos_file", "frame_id", "seed", "max_time_s", "max_iterations",
                 "save_tube", "status_period_s", "exit_after_s", "dry_run"});
  PlannerSettings s;
  s.dry_run = p.optional<bool>("dry_run", false);
  s.scenario_file = path_parameter(p, "scenario_file", true);
  s.qos_file = path_parameter(p, "qos_file", !s.dry_run);
  s.frame_id = p.optional<std::string>("frame_id", s.frame_id);
  if (p.has("seed")) s.seed = p.required<std::uint64_t>("seed");
  if (p.has("max_time_s")) s.max_time_s = p.required_positive("max_time_s");
  if (p.has("max_iterations")) {
    s.max_iterations = p.required_in_range<std::uint64_t>("max_iterations", 1, 1'000'000'000);
  }
  // Relative to the working directory: it is an output, usually given with -p or --save-tube.
  s.save_tube = p.optional<std::string>("save_tube", "");
  if (p.has("status_period_s")) s.status_period_s = p.required_positive("status_period_s");
  if (p.has("exit_after_s")) s.exit_after_s = p.required_in_range<double>("exit_after_s", 0, 1e9);
  return s;
}

std::string planner_parameters_help() {
  return R"(Parameters (ROS 2 parameter file, block /planner; -p name:=value overrides):
  scenario_file    path (required): workspace, obstacles, start, goal, bounds, planner params
  qos_file         path (required unless dry_run): QoS profiles (config/qos/vtt.yaml)
  frame_id         frame of the markers and the tube (map)
  seed             overrides the scenario's planner.seed
  max_time_s       overrides the scenario's planner.max_time_s (wall-clock budget)
  max_iterations   overrides the scenario's planner.max_iterations
  save_tube        write the tube file there (YAML, components/scenario/tube_file.hpp)
  status_period_s  /diagnostics period once planned (1.0)
  exit_after_s     0: stay alive (the tube is transient local) until SIGINT/SIGTERM;
                   > 0: exit that long after publishing (0)
  dry_run          plan and save without DDS (false)
)";
}

}  // namespace vtt::planner_node
