#include "node/node_main.hpp"

#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include "config/run_main.hpp"

namespace vtt::node {
namespace {

std::atomic<bool> g_stop{false};  // lock-free, so setting it is async-signal-safe
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void request_stop(int /*signo*/) { g_stop.store(true); }

// What "{node options}" stands for in a node's usage: the options and conventions every node
// shares (read_node_command_line reads them).
std::string common_help(const std::string& name) {
  return R"(  --dds VENDOR        DDS implementation (default: $VTT_DDS_VENDOR, $RMW_IMPLEMENTATION, cyclonedds)
  --domain ID         DDS domain (default: $ROS_DOMAIN_ID or 0)
  --dds-config FILE   vendor XML ("{vendor}" is replaced by the vendor; default $VTT_DDS_CONFIG)
  -h, --help          this text

Topic names are relative ROS names, shown here in the default namespace: with
`--ros-args -r __ns:=/robot1` they are /robot1/vtt/...; /diagnostics stays absolute.

Without --params-file the node reads its shipped config/timing.yaml (the timing all nodes
share) and config/)" +
         name + R"(.yaml (share/vtt/config/ when installed): their values are the defaults.)";
}

}  // namespace

int run_node_main(std::string_view program, const std::function<int()>& body) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  return config::run_main(program, body);
}

const std::atomic<bool>& stop_flag_on_signals() {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  return g_stop;
}

int run_node(int argc, char** argv, const NodeProgram& node,
             const std::function<int(const NodeCommandLine&)>& body) {
  return run_node_main(node.program, [&] {
    const std::optional<NodeCommandLine> command_line =
        read_node_command_line(argc, argv, node.name, node.options);
    if (!command_line) {
      std::string usage(node.usage);
      constexpr std::string_view kMarker = "{node options}";
      if (const auto at = usage.find(kMarker); at != std::string::npos) {
        usage.replace(at, kMarker.size(), common_help(node.name));
      }
      std::cout << usage << '\n' << node.parameters_help();
      return 0;
    }
    return body(*command_line);
  });
}

}  // namespace vtt::node
