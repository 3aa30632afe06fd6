#pragma once
/// The verdict on a run, computed from a RunRecord: the true state checked against the tube on
/// every ground-truth sample, and the nodes' counters. Written as summary.json.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "demo_monitor/run_record.hpp"

namespace vtt::demo {

/// A node that ended the run by failing: its name, how it ended and the last line it wrote
/// (stderr if it wrote any, else stdout), as the demo saw them in the launcher's output.
struct NodeFailure {
  std::string node;       ///< e.g. "planner"
  std::string how;        ///< e.g. "exit code 1", "killed by SIGSEGV (11)"
  std::string last_line;  ///< e.g. "planner: no tube: timeout: no tube within 5000 iterations"
};

struct RunSummary {
  bool goal_reached = false;        ///< the plant reported it (pose enclosure inside the goal)
  bool started = false;             ///< a tube was received and the robot moved
  bool always_inside_tube = false;  ///< started, samples exist, none outside the tube
  std::uint64_t truth_samples = 0;  ///< ground-truth samples checked
  std::uint64_t truth_outside = 0;  ///< of them, outside every tube box
  std::optional<double> first_outside_s;  ///< time of the first one (s since the first sample)
  /// Smallest distance of the truth to the tube's x/y faces, over the samples inside.
  std::optional<double> min_margin_m;
  double max_truth_gap_s = 0;  ///< longest interval between consecutive samples
  std::uint64_t tube_boxes = 0;
  std::uint64_t plan_id = 0;
  std::uint64_t tubes_received = 0;
  std::uint64_t commands_sent = 0;      ///< by the tracker (its status)
  std::uint64_t commands_seen = 0;      ///< on /vtt/cmd by the monitor
  std::uint64_t commands_received = 0;  ///< by the plant
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_refused = 0;
  std::vector<std::pair<std::string, std::uint64_t>> refused_by_reason;
  std::uint64_t command_deadline_misses = 0;  ///< plant side, while commands were expected
  std::uint64_t pose_deadline_misses = 0;     ///< tracker side
  std::uint64_t safe_stops = 0;
  double plant_max_pose_lateness_ms = 0;  ///< worst delay of a pose (the machine's load)
  std::vector<std::pair<std::string, std::uint64_t>> fallbacks;  ///< tracker cycles per level
  std::vector<std::pair<std::string, std::uint64_t>> validation_failures;  ///< per level
  double duration_s = 0;   ///< robot time from the first motion to the goal (or the last sample)
  double wall_time_s = 0;  ///< the whole launch, as measured by the caller
  std::optional<int> launcher_exit;  ///< vtt_launch's exit status (none: not launched by the demo)
  std::string launch;                ///< the launch file and its arguments
  /// Each node's DDS implementation as it reported it in its status: (node, vendor).
  std::vector<std::pair<std::string, std::string>> vendors;
  std::vector<NodeFailure> node_failures;  ///< nodes that died (any exit but 0 or a shutdown)
  /// The plant's disturbance mode, the factor on the declared bounds it applied, and its
  /// sensor mode (its status; "" if it did not say).
  std::string disturbance_mode;
  std::string applied_disturbance_scale;
  std::string sensor_mode;

  /// Poses the tracker found to contradict the declared model (its status model_violations).
  std::uint64_t model_violations = 0;

  /// A run outside what the proof assumes: the tracker saw the model broken, or the plant says
  /// it simulated beyond the declared disturbance bounds (applied_disturbance_scale > 1). Such a
  /// run proves nothing, whatever its outcome.
  bool assumption_violated() const;

  /// The demo's success rule: goal reached, always inside the tube, no violated assumption, no
  /// node failed, and (when the monitor ran the launch) a clean launch.
  bool success() const {
    return goal_reached && always_inside_tube && !assumption_violated() && node_failures.empty() &&
           launcher_exit.value_or(0) == 0;
  }
};

RunSummary summarize(const RunRecord& record);

/// JSON object, keys in a fixed order (the summary.json format).
std::string to_json(const RunSummary& s);

/// Human-readable lines for the terminal.
std::string to_text(const RunSummary& s);

}  // namespace vtt::demo
