#include "launch/signal_pipe.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <string>

namespace vtt::launch {

namespace {

constexpr int kCaught[] = {SIGINT, SIGTERM, SIGHUP, SIGCHLD};

// The handler needs the write end without arguments; a plain int is async-signal-safe to read.
volatile sig_atomic_t g_write_fd =
    -1;  // NOLINT(cppcoreguidelines-avoid-non-const-global-variables)

extern "C" void on_signal(int signo) {
  const int saved = errno;
  const auto byte = static_cast<unsigned char>(signo);
  // A full pipe means enough wake-ups are already queued; dropping this byte is harmless
  // for SIGCHLD (we reap with waitpid(-1)) and SIGINT/SIGTERM are queued a byte each anyway.
  [[maybe_unused]] const ssize_t n = ::write(g_write_fd, &byte, 1);
  errno = saved;
}

}  // namespace

SignalPipe::SignalPipe() {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0) {
    throw std::runtime_error(std::string("pipe2 for signals failed: ") + std::strerror(errno));
  }
  read_.reset(fds[0]);
  write_.reset(fds[1]);
  g_write_fd = fds[1];
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART | SA_NOCLDSTOP;
  for (const int s : kCaught) {
    ::sigaction(s, &sa, nullptr);
  }
  ::signal(SIGPIPE, SIG_IGN);
}

SignalPipe::~SignalPipe() {
  for (const int s : kCaught) {
    ::signal(s, SIG_DFL);
  }
  ::signal(SIGPIPE, SIG_DFL);
  g_write_fd = -1;
}

std::vector<int> SignalPipe::drain() {
  std::vector<int> out;
  unsigned char buf[64];
  for (;;) {
    const ssize_t n = ::read(read_.get(), buf, sizeof buf);
    if (n <= 0) {
      break;
    }
    for (ssize_t i = 0; i < n; ++i) {
      out.push_back(buf[i]);
    }
  }
  return out;
}

}  // namespace vtt::launch
