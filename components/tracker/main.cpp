// vtt_tracker: the validated tracker as a ROS 2 style node over raw DDS (see --help).
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "config/argument_error.hpp"
#include "config/node_parameters.hpp"
#include "config/run_main.hpp"
#include "dds/transport/command_line.hpp"
#include "scenario/scenario_loader.hpp"
#include "tracker/tracker_node.hpp"

namespace {

std::atomic<bool> g_stop{false};  // lock-free, so setting it is async-signal-safe

extern "C" void request_stop(int /*signo*/) { g_stop.store(true); }

constexpr const char* kUsage =
    R"(vtt_tracker: validated trajectory tracking (flat output, Hermite spline, endogenous dynamic
feedback). Subscribes the tube on /vtt/tube (reliable, transient local) and the pose enclosure on
/vtt/pose; for every new pose sends one command on /vtt/cmd (deadline = control period) that was
proved, by validated integration with every disturbance of the scenario's bounds, to keep the
robot inside the tube until its horizon ends (the plant brakes then); falls back to shorter
horizons, another endpoint, then a validated stop. Publishes the reference point, spline and
validated enclosure on /vtt/tracker/markers and its counters on /diagnostics. Stops commanding
when poses stop (and says so); a new tube is taken only if the robot is inside it. A tube that is
malformed, in another frame, without its start in its first box, or with a box outside the
scenario's workspace or meeting one of its obstacles is refused (log line and /diagnostics keys
tubes_refused_at_intake, last_tube_intake_refusal) and the tube in use is kept.

Usage: vtt_tracker [--scenario FILE] [--dds fastdds|cyclonedds] [--domain ID] [--dds-config FILE]
                   [--ros-args --params-file config/tracker.yaml -p name:=value -r from:=to ...]

Options:
  --scenario FILE     scenario file (overrides the scenario_file parameter)
  --dds VENDOR        DDS implementation (default: $VTT_DDS_VENDOR, $RMW_IMPLEMENTATION, cyclonedds)
  --domain ID         DDS domain (default: $ROS_DOMAIN_ID or 0)
  --dds-config FILE   vendor XML ("{vendor}" is replaced by the vendor; default $VTT_DDS_CONFIG)
  -h, --help          this text

Exit status: 0 shutdown requested (or the goal reached by max_run_time_s), 1 goal not reached by
max_run_time_s or a run-time failure, 2 bad arguments or configuration (file:line: problem).
)";

int run(int argc, char** argv) {
  using vtt::config::ArgumentError;
  const vtt::config::RosArguments ros = vtt::config::parse_ros_arguments(argc, argv);
  std::vector<std::string> args = ros.program_args;
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") {
      std::cout << kUsage << '\n' << vtt::tracker_node::tracker_parameters_help();
      return 0;
    }
  }
  vtt::dds::ParticipantOptions options;
  std::optional<std::string> scenario_file;
  try {
    options = vtt::dds::participant_options_from_environment("tracker");
    vtt::dds::consume_participant_args(args, options);
    scenario_file = vtt::dds::consume_option(args, "--scenario");
  } catch (const std::invalid_argument& e) {
    throw ArgumentError(0, "", e.what());
  }
  if (args.size() > 1) throw ArgumentError(1, args[1], "unknown option");
  const vtt::config::NodeIdentity identity("tracker", "/", ros);
  options.node_name = identity.name();
  options.node_namespace = identity.name_space();
  vtt::config::ParameterSet parameters = vtt::config::load_node_parameters(ros, identity);
  if (scenario_file) parameters.set({"scenario_file", *scenario_file, {}});
  const vtt::tracker_node::NodeSettings settings =
      vtt::tracker_node::node_settings_from(parameters);
  const vtt::Scenario scenario = vtt::scenario::load_scenario(settings.scenario_file);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  vtt::tracker_node::TrackerNode node(options, identity, settings, scenario);
  return node.run(g_stop, std::cout, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  // Line-buffered even into the launcher's pipe, so every log line arrives when it happens.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return vtt::config::run_main("vtt_tracker", [&] { return run(argc, argv); });
}
