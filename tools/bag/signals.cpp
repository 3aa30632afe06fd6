#include "tools/bag/signals.hpp"

#include <csignal>

namespace vtt::bag {
namespace {

volatile std::sig_atomic_t g_stop = 0;  // NOLINT: written by the signal handler only
void on_signal(int /*signal*/) { g_stop = 1; }

}  // namespace

void install_signal_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool stop_requested() { return g_stop != 0; }

}  // namespace vtt::bag
