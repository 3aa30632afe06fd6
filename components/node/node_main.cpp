#include "node/node_main.hpp"

#include <csignal>
#include <cstdio>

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

}  // namespace vtt::node
