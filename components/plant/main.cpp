// vtt_plant: the simulated Dubins car as a ROS 2 style node over raw DDS (see --help).
#include <csignal>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "config/argument_error.hpp"
#include "config/node_parameters.hpp"
#include "config/run_main.hpp"
#include "dds/transport/command_line.hpp"
#include "plant/plant_node.hpp"
#include "plant/plant_topics.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

std::atomic<bool> g_stop{false};  // lock-free, so setting it is async-signal-safe

extern "C" void request_stop(int /*signo*/) { g_stop.store(true); }

constexpr const char* kUsage =
    R"(vtt_plant: the simulated Dubins car (true state in closed form, seeded actuation
disturbances inside the scenario's bounds). Publishes the pose enclosure (a box containing the
true state, not centred on it) on /vtt/pose and its midpoint on /vtt/pose_midpoint, applies
commands from /vtt/cmd inside their validity window, refuses late, expired, out-of-bounds,
non-finite and old commands, brakes at once when commands stop, and reports on /diagnostics.
The true state leaves the process only on /vtt/debug/ground_truth (tests and figures).

Usage: vtt_plant [--scenario FILE] [--dds fastdds|cyclonedds] [--domain ID] [--dds-config FILE]
                 [--ros-args --params-file config/plant.yaml -p name:=value -r from:=to ...]

Options:
  --scenario FILE     scenario file (overrides the scenario_file parameter)
  --dds VENDOR        DDS implementation (default: $VTT_DDS_VENDOR, $RMW_IMPLEMENTATION, cyclonedds)
  --domain ID         DDS domain (default: $ROS_DOMAIN_ID or 0)
  --dds-config FILE   vendor XML ("{vendor}" is replaced by the vendor; default $VTT_DDS_CONFIG)
  -h, --help          this text

Exit status: 0 goal reached (or shutdown requested by SIGINT/SIGTERM), 1 goal not reached within
max_run_time_s or a run-time failure, 2 bad arguments or configuration (file:line: problem).
)";

int run(int argc, char** argv) {
  using vtt::config::ArgumentError;
  const vtt::config::RosArguments ros = vtt::config::parse_ros_arguments(argc, argv);
  std::vector<std::string> args = ros.program_args;
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") {
      std::cout << kUsage << '\n' << vtt::plant_node::plant_parameters_help();
      return 0;
    }
  }
  vtt::dds::ParticipantOptions options;
  std::optional<std::string> scenario_file;
  try {
    options = vtt::dds::participant_options_from_environment("plant");
    vtt::dds::consume_participant_args(args, options);
    scenario_file = vtt::dds::consume_option(args, "--scenario");
  } catch (const std::invalid_argument& e) {
    throw ArgumentError(0, "", e.what());
  }
  if (args.size() > 1) throw ArgumentError(1, args[1], "unknown option");
  const vtt::config::NodeIdentity identity("plant", "/", ros);
  options.node_name = identity.name();
  options.node_namespace = identity.name_space();
  vtt::config::ParameterSet parameters = vtt::config::load_node_parameters(ros, identity);
  if (scenario_file) parameters.set({"scenario_file", *scenario_file, {}});
  const vtt::plant_node::PlantSettings settings = vtt::plant_node::plant_settings_from(parameters);
  const vtt::Scenario scenario = vtt::scenario::load_scenario(settings.scenario_file);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  vtt::plant_node::PlantNode node(options, identity, settings, scenario);
  return node.run(g_stop, std::cout, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  // Line-buffered even into the launcher's pipe, so every log line arrives when it happens.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return vtt::config::run_main("vtt_plant", [&] { return run(argc, argv); });
}
