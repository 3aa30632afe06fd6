#include "launch/run_outcome.hpp"

#include <sys/wait.h>

#include "launch/process_table.hpp"

namespace vtt::launch {

namespace {

constexpr int kFailure = 1;
constexpr int kTimeoutStatus = 124;
constexpr int kSignalBase = 128;

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& s : items) {
    out += (out.empty() ? "" : ", ") + s;
  }
  return out;
}

}  // namespace

int status_code(int wait_status) {
  if (WIFEXITED(wait_status)) {
    return WEXITSTATUS(wait_status);
  }
  if (WIFSIGNALED(wait_status)) {
    return kSignalBase + WTERMSIG(wait_status);
  }
  return kFailure;
}

std::string describe_status(int wait_status) {
  if (WIFEXITED(wait_status)) {
    return "exit code " + std::to_string(WEXITSTATUS(wait_status));
  }
  if (WIFSIGNALED(wait_status)) {
    const int s = WTERMSIG(wait_status);
    return std::string("killed by ") + signal_name(s) + " (" + std::to_string(s) + ")";
  }
  return "unknown status " + std::to_string(wait_status);
}

void RunOutcome::end(EndReason r) {
  if (reason_ == EndReason::kNone) {
    reason_ = r;
  }
}

void RunOutcome::node_died(const std::string& label, int wait_status, bool will_respawn) {
  if (!will_respawn && status_code(wait_status) != 0) {
    failures_.push_back(label + " " + describe_status(wait_status));
  }
}

void RunOutcome::trigger_exited(const std::string& label, int wait_status) {
  if (reason_ == EndReason::kNone) {
    trigger_label_ = label;
    trigger_status_ = status_code(wait_status);
  }
  end(EndReason::kTriggerExited);
}

void RunOutcome::launcher_signal(int signo) {
  if (reason_ == EndReason::kNone) {
    signal_ = signo;
  }
  end(EndReason::kSignal);
}

void RunOutcome::timed_out() { end(EndReason::kTimeout); }

void RunOutcome::all_exited() { end(EndReason::kAllExited); }

void RunOutcome::start_failed(const std::string& label) {
  failures_.push_back(label + " could not be started");
  end(EndReason::kStartFailure);
}

void RunOutcome::escalated(const std::string& label, int signo) {
  escalations_.push_back(label + " needed " + signal_name(signo));
}

int RunOutcome::exit_status() const {
  const bool clean = failures_.empty() && escalations_.empty();
  switch (reason_) {
    case EndReason::kTriggerExited:
      return trigger_status_ != 0 ? trigger_status_ : (clean ? 0 : kFailure);
    case EndReason::kSignal:
      return kSignalBase + signal_;
    case EndReason::kTimeout:
      return kTimeoutStatus;
    case EndReason::kAllExited:
      return clean ? 0 : kFailure;
    case EndReason::kStartFailure:
    case EndReason::kNone:
      break;
  }
  return kFailure;
}

std::string RunOutcome::explanation() const {
  std::string why;
  switch (reason_) {
    case EndReason::kTriggerExited:
      why = trigger_label_ + " (on_exit: shutdown) exited with status " +
            std::to_string(trigger_status_);
      break;
    case EndReason::kSignal:
      why = std::string("the launcher received ") + signal_name(signal_);
      break;
    case EndReason::kTimeout:
      why = "--timeout expired";
      break;
    case EndReason::kAllExited:
      why = "all processes exited";
      break;
    case EndReason::kStartFailure:
      why = "a process could not be started";
      break;
    case EndReason::kNone:
      why = "no reason recorded";
      break;
  }
  if (!failures_.empty()) {
    why += "; failed: " + join(failures_);
  }
  if (!escalations_.empty()) {
    why += "; unclean shutdown: " + join(escalations_);
  }
  return why;
}

}  // namespace vtt::launch
