#include "node/node_main.hpp"

#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>

#include "config/run_main.hpp"

namespace vtt::node {
namespace {

std::atomic<bool> g_stop{false};  // lock-free, so setting it is async-signal-safe
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void request_stop(int /*signo*/) { g_stop.store(true); }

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
      std::cout << node.usage << '\n' << node.parameters_help();
      return 0;
    }
    return body(*command_line);
  });
}

}  // namespace vtt::node
