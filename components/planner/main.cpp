// vtt_planner: the box-RRT planner as a ROS 2 style node over raw DDS (see --help).
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "config/argument_error.hpp"
#include "config/node_parameters.hpp"
#include "config/run_main.hpp"
#include "dds/transport/command_line.hpp"
#include "dds/transport/participant_options.hpp"
#include "planner/dds_plan_publisher.hpp"
#include "planner/planner_node.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

std::atomic<bool> g_stop{false};  // lock-free, so setting it is async-signal-safe

extern "C" void request_stop(int /*signo*/) { g_stop.store(true); }

constexpr const char* kUsage =
    R"(vtt_planner: validated box-RRT planner. Plans the scenario (progress on stdout), checks the
tube independently, then publishes it on /vtt/tube (DDS topic rt/vtt/tube; reliable, transient
local, depth 1, so late joiners get it), the rviz scene (obstacles, goal, tube) as
visualization_msgs/MarkerArray on /vtt/planner/markers, and its status on /diagnostics. Stays
alive until SIGINT/SIGTERM (or exit_after_s) so the tube remains available.

Usage: vtt_planner [--scenario FILE] [--save-tube FILE] [--dry-run]
                   [--dds fastdds|cyclonedds] [--domain ID] [--dds-config FILE]
                   [--ros-args --params-file config/planner.yaml -p name:=value -r from:=to ...]

Options:
  --scenario FILE     scenario file (overrides the scenario_file parameter)
  --save-tube FILE    also write the tube to FILE (YAML; components/scenario/tube_file.hpp),
                      for vtt_figure5 (overrides save_tube)
  --dry-run           plan, print and save, without DDS; exit at once
  --dds VENDOR        DDS implementation (default: $VTT_DDS_VENDOR, $RMW_IMPLEMENTATION, cyclonedds)
  --domain ID         DDS domain (default: $ROS_DOMAIN_ID or 0)
  --dds-config FILE   vendor XML ("{vendor}" is replaced by the vendor; default $VTT_DDS_CONFIG)
  -h, --help          this text

Exit status: 0 a tube was published (then shutdown requested, or exit_after_s passed), 1 no tube
(timeout, invalid start or goal, start in collision: the reason is printed), 2 bad arguments or
configuration (file:line: problem).
)";

int run(int argc, char** argv) {
  using vtt::config::ArgumentError;
  const vtt::config::RosArguments ros = vtt::config::parse_ros_arguments(argc, argv);
  std::vector<std::string> args = ros.program_args;
  vtt::dds::ParticipantOptions options;
  std::optional<std::string> scenario_file, save_tube;
  bool dry_run = false;
  for (auto it = args.begin() + 1; it != args.end();) {
    if (*it == "--help" || *it == "-h") {
      std::cout << kUsage << '\n' << vtt::planner_node::planner_parameters_help();
      return 0;
    }
    if (*it == "--dry-run") {
      dry_run = true;
      it = args.erase(it);
    } else {
      ++it;
    }
  }
  try {
    options = vtt::dds::participant_options_from_environment("planner");
    vtt::dds::consume_participant_args(args, options);
    scenario_file = vtt::dds::consume_option(args, "--scenario");
    save_tube = vtt::dds::consume_option(args, "--save-tube");
  } catch (const std::invalid_argument& e) {
    throw ArgumentError(0, "", e.what());
  }
  if (args.size() > 1) throw ArgumentError(1, args[1], "unknown option");
  const vtt::config::NodeIdentity identity("planner", "/", ros);
  options.node_name = identity.name();
  options.node_namespace = identity.name_space();
  vtt::config::ParameterSet parameters = vtt::config::load_node_parameters(ros, identity);
  if (scenario_file) parameters.set({"scenario_file", *scenario_file, {}});
  if (save_tube) parameters.set({"save_tube", *save_tube, {}});
  if (dry_run) parameters.set({"dry_run", true, {}});
  const vtt::planner_node::PlannerSettings settings =
      vtt::planner_node::planner_settings_from(parameters);
  const vtt::Scenario scenario = vtt::scenario::load_scenario(settings.scenario_file);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::unique_ptr<vtt::planner_node::DdsPlanPublisher> publisher;
  if (!settings.dry_run) {
    publisher = std::make_unique<vtt::planner_node::DdsPlanPublisher>(
        options, identity, vtt::dds::load_qos_profiles(settings.qos_file));
  }
  vtt::planner_node::PlannerNode node(settings, scenario, identity.fully_qualified_name(),
                                      publisher.get());
  return node.run(g_stop, std::cout, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  // Line-buffered even into the launcher's pipe, so every progress line arrives when it happens.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return vtt::config::run_main("vtt_planner", [&] { return run(argc, argv); });
}
