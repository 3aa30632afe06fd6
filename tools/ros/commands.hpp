#pragma once
// The vtt_ros subcommands, each printing what the ros2 command of the same name prints.
#include <chrono>
#include <iosfwd>
#include <string>
#include <vector>

#include "tools/ros/graph_session.hpp"

namespace vtt::ros_cli {

struct CommonOptions {
  double spin_time_s = 2.0;     ///< how long to wait for discovery
  bool include_hidden = false;  ///< --include-hidden-topics / --all
  /// When the command began: --timeout and --duration count from here, discovery included.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

/// Every DDS participant and endpoint discovered (any topic, not only ROS ones).
int dds_endpoints(GraphSession& s, const CommonOptions& o, std::ostream& out);
int node_list(GraphSession& s, const CommonOptions& o, std::ostream& out);
int node_info(GraphSession& s, const CommonOptions& o, const std::string& node, std::ostream& out);
int topic_list(GraphSession& s, const CommonOptions& o, bool show_types, std::ostream& out);
int topic_info(GraphSession& s, const CommonOptions& o, const std::string& topic, bool verbose,
               std::ostream& out);

struct EchoOptions {
  std::string topic;
  std::string type;      ///< empty: taken from the graph
  int count = 0;         ///< stop after this many messages (0: until interrupted or timeout)
  double timeout_s = 0;  ///< end this long after the start, discovery included (0: never)
};
/// Prints each message as YAML. Without a publisher after the spin time it warns, as ros2 does;
/// without a type it then waits for a publisher to learn it. 1 when nothing was printed (or
/// fewer than `count`), 0 otherwise.
int topic_echo(GraphSession& s, const CommonOptions& o, const EchoOptions& e, std::ostream& out);

struct HzOptions {
  std::string topic;
  std::string type;
  std::size_t window = 10000;  ///< samples in the statistics window (ros2 topic hz's default)
  double duration_s = 0;       ///< end this long after the start, discovery included (0: never)
};
/// Prints the receive rate every second; waits for a publisher as topic_echo does. 1 when
/// nothing was received.
int topic_hz(GraphSession& s, const CommonOptions& o, const HzOptions& h, std::ostream& out);

/// Set by SIGINT/SIGTERM: long-running commands stop and print what they have.
bool stop_requested();
void install_signal_handlers();

}  // namespace vtt::ros_cli
