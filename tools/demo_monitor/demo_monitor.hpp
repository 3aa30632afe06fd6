#pragma once
/// The demo's observer: a DDS participant that subscribes to everything a run produces (tube,
/// ground truth, poses, commands, the tracker's reference points, every node's status) and
/// keeps it in a RunRecord, plus a live view for the progress line. It publishes nothing, so it
/// cannot influence the run.
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "demo_monitor/run_record.hpp"
#include "demo_monitor/tube_containment.hpp"

namespace vtt::demo {

struct MonitorOptions {
  dds::ParticipantOptions participant;  ///< vendor, domain, vendor XML
  std::string qos_file;                 ///< config/qos/vtt.yaml
  /// The tracker's visualization_msgs/MarkerArray (config/rviz/README.md); the points of the
  /// markers in namespace `reference_ns` (its Hermite spline) are the reference points.
  std::string reference_topic = "/vtt/tracker/markers";
  std::string reference_ns = "reference";
  /// Only arrays that also hold a marker of this namespace count (the tracker's validated
  /// horizon enclosure: a command was sent in that cycle, so the reference point was used;
  /// other cycles publish a placeholder reference). Empty: every array.
  std::string command_ns = "horizon_enclosure";
};

/// The live view: where the robot is along the tube, and the counters so far.
struct Progress {
  double elapsed_s = 0;            ///< since the first ground-truth sample
  std::optional<std::size_t> box;  ///< the tube box holding the true state
  std::size_t boxes = 0;           ///< 0 until the tube arrived
  std::optional<double> distance_to_goal_m;
  std::uint64_t truth_samples = 0;
  std::uint64_t truth_outside = 0;  ///< samples outside the tube so far (live check)
  std::uint64_t commands_seen = 0;
  std::uint64_t commands_refused = 0;  ///< by the plant
  std::uint64_t deadline_misses = 0;   ///< command (plant) + pose (tracker)
  std::string fallbacks;               ///< per level, from the tracker's status
  std::string plant_state;
};

/// One line for the terminal: "t 12.3 s | box 45/120 | goal 3.21 m | cmds 600 ...".
std::string progress_line(const Progress& p);

class DemoMonitor {
 public:
  /// Creates the participant and the readers. Throws like vtt::dds::Participant.
  explicit DemoMonitor(const MonitorOptions& options);
  ~DemoMonitor();
  DemoMonitor(const DemoMonitor&) = delete;
  DemoMonitor& operator=(const DemoMonitor&) = delete;

  /// A copy of everything collected so far.
  RunRecord snapshot() const;
  Progress progress() const;
  /// True once the plant's status says goal_reached.
  bool goal_reached() const;

 private:
  void on_truth(const msg::StateStamped& s);
  void on_tube(const msg::Tube& t);
  void on_markers(const msg::MarkerArray& m, const std::string& ns, const std::string& command_ns);
  void on_status(const msg::DiagnosticArray& a);

  mutable std::mutex mutex_;  // guards record_, live_, live_*
  RunRecord record_;
  std::optional<TubeContainment> live_;
  std::optional<std::size_t> live_box_;
  std::uint64_t live_outside_ = 0;
  dds::QosProfiles qos_;
  dds::Participant participant_;
  // Readers last: destroyed first, so no callback runs during the teardown.
  struct Readers;
  std::unique_ptr<Readers> readers_;
};

}  // namespace vtt::demo
