#pragma once
// The self-pipe trick: signal handlers only write the signal number into a pipe, and the
// supervisor's poll loop reads it, so all real work happens outside signal context.

#include <vector>

#include "launch/unique_fd.hpp"

namespace vtt::launch {

/// Catches SIGINT, SIGTERM, SIGHUP and SIGCHLD into a pipe; ignores SIGPIPE. One instance at a
/// time per process; the destructor restores the default dispositions.
class SignalPipe {
 public:
  SignalPipe();
  ~SignalPipe();
  SignalPipe(const SignalPipe&) = delete;
  SignalPipe& operator=(const SignalPipe&) = delete;

  /// The read end, for poll(POLLIN).
  [[nodiscard]] int fd() const { return read_.get(); }
  /// The signals caught since the last call, in arrival order.
  [[nodiscard]] std::vector<int> drain();

 private:
  UniqueFd read_;
  UniqueFd write_;
};

}  // namespace vtt::launch
