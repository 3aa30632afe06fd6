// vtt_planner: the box-RRT planner as a ROS 2 style node over raw DDS (see --help).
#include <atomic>
#include <iostream>
#include <memory>
#include <optional>

#include "config/node_log.hpp"
#include "node/node_command_line.hpp"
#include "node/node_main.hpp"
#include "planner/dds_plan_publisher.hpp"
#include "planner/planner_node.hpp"
#include "ros2/graph/rosout_log.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

constexpr const char* kUsage =
    R"(vtt_planner: validated box-RRT planner. Plans the scenario (progress on stdout), checks the
tube independently, then publishes it on /vtt/tube (DDS topic rt/vtt/tube; reliable, transient
local, depth 1, so late joiners get it), the rviz scene (obstacles, goal, tube) as
visualization_msgs/MarkerArray on /vtt/planner/markers, and its status on /diagnostics. Stays
alive until SIGINT/SIGTERM (or exit_after_s) so the tube remains available.
With -p goal_source:=topic it plans for each goal received on /goal_pose instead
(geometry_msgs/PoseStamped, rviz's "2D Goal Pose"; goal box = position +- goal_tolerance_m),
from the robot's latest enclosure on /vtt/pose; a goal outside the workspace or in an obstacle is
refused (log and /diagnostics) and nothing is published. With -p map_source:=topic the
obstacles and the workspace come from /map (nav_msgs/OccupancyGrid, e.g. vtt_map_server;
occupied and unknown cells are obstacles), replaced by each new map.

Usage: vtt_planner [--scenario FILE] [--save-tube FILE] [--dry-run]
                   [--dds fastdds|cyclonedds] [--domain ID] [--dds-config FILE]
                   [--ros-args --params-file config/planner.yaml -p name:=value -r from:=to ...]

Options:
  --scenario FILE     scenario file (overrides the scenario_file parameter)
  --save-tube FILE    also write the tube to FILE (YAML; components/scenario/tube_file.hpp),
                      for vtt_figure5 (overrides save_tube)
  --dry-run           plan, print and save, without DDS; exit at once
{node options}

Exit status: 0 a tube was published (then shutdown requested, or exit_after_s passed), 1 no tube
(the reason is printed: unsolvable, proved before the search by a paving of the free space;
timeout, none found within the budget; invalid start or goal; start in collision), 2 bad
arguments or configuration (file:line: problem).
)";

int run(const vtt::node::NodeCommandLine& command_line) {
  const vtt::planner_node::PlannerSettings settings =
      vtt::planner_node::planner_settings_from(command_line.parameters);
  const vtt::Scenario scenario = vtt::scenario::load_scenario(settings.scenario_file);
  const std::atomic<bool>& stop = vtt::node::stop_flag_on_signals();
  std::unique_ptr<vtt::planner_node::DdsPlanPublisher> publisher;
  if (!settings.dry_run) {
    publisher = std::make_unique<vtt::planner_node::DdsPlanPublisher>(
        command_line.participant, command_line.identity,
        vtt::dds::load_qos_profiles(settings.qos_file),
        settings.goal_source == vtt::planner_node::PlannerSettings::GoalSource::kTopic,
        settings.map_source == vtt::planner_node::PlannerSettings::MapSource::kTopic);
  }
  vtt::planner_node::PlannerNode node(settings, scenario,
                                      command_line.identity.fully_qualified_name(), publisher.get(),
                                      publisher.get());
  vtt::config::NodeLog log(command_line.identity, command_line.ros,
                           vtt::config::LogSeverity::kError);
  std::optional<vtt::ros2::RosoutLog> rosout;  // a dry run has no participant
  if (publisher) rosout.emplace(log.logger(), publisher->participant(), publisher->graph());
  return node.run(stop, log.out(), log.err());
}

}  // namespace

int main(int argc, char** argv) {
  return vtt::node::run_node(argc, argv,
                             {"vtt_planner",
                              "planner",
                              kUsage,
                              vtt::planner_node::planner_parameters_help,
                              {{"--scenario", "scenario_file"},
                               {"--save-tube", "save_tube"},
                               {"--dry-run", "dry_run", /*flag=*/true}}},
                             run);
}
