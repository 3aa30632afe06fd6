#pragma once
/// What every node process's main does around its work (vtt_planner, vtt_plant, vtt_tracker):
/// line-buffered stdout, run_main's error handling, and a stop flag set by SIGINT/SIGTERM.
#include <atomic>
#include <functional>
#include <string_view>

namespace vtt::node {

/// Makes stdout line-buffered, so every log line reaches a launcher's pipe when it happens, then
/// returns run_main(program, body).
int run_node_main(std::string_view program, const std::function<int()>& body);

/// Installs SIGINT and SIGTERM handlers that set the returned flag (how ros2 launch stops a
/// node) and returns it. Call it when setup is done, right before the node runs: until then a
/// signal ends the process the default way.
const std::atomic<bool>& stop_flag_on_signals();

}  // namespace vtt::node
