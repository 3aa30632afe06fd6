// vtt_plant: the simulated Dubins car as a ROS 2 style node over raw DDS (see --help).
#include <atomic>
#include <iostream>
#include <optional>

#include "node/node_command_line.hpp"
#include "node/node_main.hpp"
#include "plant/plant_node.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

constexpr const char* kUsage =
    R"(vtt_plant: the simulated Dubins car (true state in closed form, seeded actuation
disturbances inside the scenario's bounds). Publishes the pose enclosure (a box containing the
true state, not centred on it) on /vtt/pose and its midpoint on /vtt/pose_midpoint, applies
commands from /vtt/cmd inside their validity window, refuses late, expired, out-of-bounds,
non-finite and old commands, brakes at once when commands stop, and reports on /diagnostics.
The true state leaves the process only on /vtt/debug/ground_truth (tests and figures).

Topic names are relative ROS names, shown here in the default namespace: with
`--ros-args -r __ns:=/robot1` they are /robot1/vtt/...; /diagnostics stays absolute.

Usage: vtt_plant [--scenario FILE] [--dds fastdds|cyclonedds] [--domain ID] [--dds-config FILE]
                 [--ros-args --params-file config/plant.yaml -p name:=value -r from:=to ...]

Without --params-file the node reads its shipped config/plant.yaml (share/vtt/config/ when
installed): its values are the defaults.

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
  const std::optional<vtt::node::NodeCommandLine> command_line =
      vtt::node::read_node_command_line(argc, argv, "plant", {{"--scenario", "scenario_file"}});
  if (!command_line) {
    std::cout << kUsage << '\n' << vtt::plant_node::plant_parameters_help();
    return 0;
  }
  const vtt::plant_node::PlantSettings settings =
      vtt::plant_node::plant_settings_from(command_line->parameters);
  const vtt::Scenario scenario = vtt::scenario::load_scenario(settings.scenario_file);
  const std::atomic<bool>& stop = vtt::node::stop_flag_on_signals();
  vtt::plant_node::PlantNode node(command_line->participant, command_line->identity, settings,
                                  scenario);
  return node.run(stop, std::cout, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
  return vtt::node::run_node_main("vtt_plant", [&] { return run(argc, argv); });
}
