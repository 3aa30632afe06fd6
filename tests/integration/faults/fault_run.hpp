#pragma once
// One run of the system for a fault test: a DDS domain of the faults range (160-169) taken by
// lease, the demo monitor and the fault probe on it, and vtt_launch on
// bringup/test/faults.launch.yaml with the test's arguments (vendors, respawn, plant or not).
#include <sys/types.h>

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "../launch/launcher_process.hpp"
#include "../launch/temp_dir.hpp"
#include "../plant/domain_lease.hpp"
#include "demo_monitor/demo_monitor.hpp"
#include "fault_probe.hpp"

namespace vtt::faults {

inline const std::string kSource = VTT_SOURCE_DIR;
/// The loopback vendor XML every test uses unless it needs another.
inline const std::string kLoopbackXml = kSource + "/config/dds/loopback.{vendor}.xml";

/// Which vendor each node runs on.
struct Arrangement {
  const char* name;
  const char* planner;
  const char* tracker;
  const char* plant;
};
/// The demo's default: tube, poses and commands all cross vendors.
inline constexpr Arrangement kMixed{"mixed", "fastdds", "cyclonedds", "fastdds"};
/// The other way round: the tracker on Fast DDS, planner and plant on Cyclone DDS.
inline constexpr Arrangement kInverse{"inverse", "cyclonedds", "fastdds", "cyclonedds"};
inline constexpr Arrangement kAllFastDds{"fastdds", "fastdds", "fastdds", "fastdds"};

class FaultRun {
 public:
  /// Starts the launch with `args` (name:=value) added to the arrangement's vendors.
  FaultRun(const Arrangement& arrangement, std::vector<std::string> args,
           const std::string& vendor_xml = kLoopbackXml);

  [[nodiscard]] int domain() const { return lease_.domain(); }
  demo::DemoMonitor& monitor() { return monitor_; }
  FaultProbe& probe() { return probe_; }
  launch::testing::LauncherProcess& launch() { return launch_; }

  /// Reads the launcher's output for `s` seconds (its pipes must not fill up: a node whose
  /// output the launcher cannot forward would block).
  void pump(double s);
  /// Pumps until `done()` or `timeout_s`; returns done().
  bool wait_until(const std::function<bool()>& done, double timeout_s);
  /// Waits until the robot has moved for `robot_s` seconds of ground truth.
  bool wait_moving(double robot_s, double timeout_s = 90);
  /// Waits until the robot moves faster than `speed` [m/s] over the newest 0.1 s of ground
  /// truth (a fault is injected into a moving robot, not into one a fallback stopped).
  bool wait_speed(double speed, double timeout_s = 30);
  /// The pid of node `label` ("tracker-2") at its `nth` start, waiting up to `timeout_s` for the
  /// launcher to report it; -1 on timeout.
  pid_t pid_of(const std::string& label, int nth = 1, double timeout_s = 30);
  /// The lines a node printed ("[label] ..."), from the launcher's stdout and stderr.
  [[nodiscard]] std::string lines_of(const std::string& label) const;
  /// Summary and launcher output tails, for failure messages.
  [[nodiscard]] std::string context() const;

 private:
  ::vtt::testing::DomainLease lease_;
  launch::testing::TempDir logs_;
  demo::DemoMonitor monitor_;
  FaultProbe probe_;
  launch::testing::LauncherProcess launch_;
};

/// The system clock (ROS time, the ground truth's stamps) now [ns].
std::int64_t now_ns();
/// Seconds between two stamps.
inline double seconds_between(std::int64_t from_ns, std::int64_t to_ns) {
  return static_cast<double>(to_ns - from_ns) * 1e-9;
}

}  // namespace vtt::faults
