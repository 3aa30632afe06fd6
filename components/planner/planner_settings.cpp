#include "planner/planner_settings.hpp"

#include <limits>

#include "config/parameter_table.hpp"

namespace vtt::planner_node {

namespace {

using S = PlannerSettings;
using Table = config::ParameterTable<S>;

const Table& table() {
  static const Table kTable(
      "/planner",
      {Table::value("dry_run", &S::dry_run, "plan and save without DDS"),
       Table::path("scenario_file", &S::scenario_file,
                   "workspace, obstacles, start, goal, bounds, planner params"),
       Table::path("qos_file", &S::qos_file,
                   "required unless dry_run: QoS profiles (config/qos/vtt.yaml)",
                   [](const S& s) { return !s.dry_run; }),
       Table::value("frame_id", &S::frame_id, "frame of the markers and the tube"),
       Table::value("seed", &S::seed, "overrides the scenario's planner.seed"),
       Table::number("max_time_s", &S::max_time_s, config::positive_up_to(1e9), "s",
                     "overrides the scenario's planner.max_time_s (wall-clock budget)"),
       Table::number("max_iterations", &S::max_iterations, config::between(1, 1e9), "",
                     "overrides the scenario's planner.max_iterations"),
       // Relative to the working directory: it is an output, usually given with -p or --save-tube.
       Table::value("save_tube", &S::save_tube,
                    "write the tube file there (YAML, components/scenario/tube_file.hpp)"),
       Table::number("status_period_s", &S::status_period_s, config::positive_up_to(1e9), "s",
                     "/diagnostics period once planned"),
       Table::number("exit_after_s", &S::exit_after_s, config::between(0, 1e9), "s",
                     "0: stay alive (the tube is transient local) until SIGINT/SIGTERM;\n"
                     "> 0: exit that long after publishing"),
       Table::choice("goal_source", &S::goal_source,
                     {{"scenario", S::GoalSource::kScenario}, {"topic", S::GoalSource::kTopic}},
                     "plan the scenario's goal once, or each goal on /goal_pose\n"
                     "(geometry_msgs/PoseStamped, rviz's 2D Goal Pose) from the robot's pose"),
       Table::choice("map_source", &S::map_source,
                     {{"scenario", S::MapSource::kScenario}, {"topic", S::MapSource::kTopic}},
                     "obstacles and workspace from the scenario, or from /map\n"
                     "(nav_msgs/OccupancyGrid: occupied and unknown cells are obstacles)"),
       Table::number("goal_tolerance_m", &S::goal_tolerance_m, config::positive_up_to(1e6), "m",
                     "/goal_pose: goal box = position +- this in x and y"),
       Table::number("goal_heading_tolerance_rad", &S::goal_heading_tolerance_rad,
                     config::between(1e-9, std::numeric_limits<double>::infinity()), "rad",
                     "/goal_pose: heading = yaw +- this (.inf: any heading)")});
  return kTable;
}

}  // namespace

PlannerSettings planner_settings_from(const config::ParameterSet& p) { return table().read(p); }

std::string planner_parameters_help() { return table().help(); }

}  // namespace vtt::planner_node
