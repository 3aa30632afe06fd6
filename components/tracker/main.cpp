// vtt_tracker: the validated tracker as a ROS 2 style node over raw DDS (see --help).
#include "node/node_main.hpp"
#include "tracker/tracker_node.hpp"

namespace {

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
{node options}

Exit status: 0 shutdown requested (or the goal reached by max_run_time_s), 1 goal not reached by
max_run_time_s or a run-time failure, 2 bad arguments or configuration (file:line: problem).
)";

}  // namespace

int main(int argc, char** argv) {
  return vtt::node::run_node<vtt::tracker_node::TrackerNode>(
      argc, argv, {"vtt_tracker", "tracker", kUsage, vtt::tracker_node::tracker_parameters_help},
      vtt::tracker_node::node_settings_from);
}
