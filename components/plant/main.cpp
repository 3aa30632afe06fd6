// vtt_plant: the simulated Dubins car as a ROS 2 style node over raw DDS (see --help).
#include "node/node_main.hpp"
#include "plant/plant_node.hpp"

namespace {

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
{node options}

Exit status: 0 goal reached (or shutdown requested by SIGINT/SIGTERM), 1 goal not reached within
max_run_time_s or a run-time failure, 2 bad arguments or configuration (file:line: problem).
)";

}  // namespace

int main(int argc, char** argv) {
  return vtt::node::run_node<vtt::plant_node::PlantNode>(
      argc, argv, {"vtt_plant", "plant", kUsage, vtt::plant_node::plant_parameters_help},
      vtt::plant_node::plant_settings_from);
}
