#include "launch/supervisor.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>

#include "launch/child_process.hpp"
#include "launch/launch_error.hpp"
#include "launch/process_table.hpp"

namespace vtt::launch {

namespace {

constexpr size_t kReadChunk = size_t{64} * 1024;
constexpr int kMaxReadsPerWakeup = 16;  // fairness between chatty and quiet children
constexpr std::chrono::seconds kSigkillRepeat{1};

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(s));
}

std::string format_seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

}  // namespace

Supervisor::Supervisor(std::vector<NodeSpec> nodes, SupervisorOptions options, OutputSink& sink)
    : options_(options), sink_(sink) {
  nodes_.reserve(nodes.size());
  for (NodeSpec& spec : nodes) {
    Managed m;
    m.spec = std::move(spec);
    nodes_.push_back(std::move(m));
  }
}

int Supervisor::run() {
  // Orphans of a dying node become our children, so we reap and, at shutdown, stop them.
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);
  if (options_.timeout_s) {
    timeout_at_ = Clock::now() + seconds(*options_.timeout_s);
  }
  for (Managed& node : nodes_) {
    if (!start(node)) {
      outcome_.start_failed(node.spec.cmd.label);
      begin_shutdown("a process could not be started");
      break;
    }
  }
  for (;;) {
    reap();
    handle_timers();
    if (stage_ == Stage::kRunning && nothing_left_running()) {
      outcome_.all_exited();
      begin_shutdown("all processes exited");
    }
    if (stage_ != Stage::kRunning && !has_children_) {
      break;
    }
    wait_for_events();
  }
  finish();
  return outcome_.exit_status();
}

bool Supervisor::start(Managed& node) {
  drain(node);  // output of a previous instance goes out before the new one's
  node.out.reset();
  node.err.reset();
  try {
    SpawnedProcess p = spawn_process(node.spec.cmd);
    node.pid = p.pid;
    node.pgid = p.pid;
    node.out = std::move(p.out);
    node.err = std::move(p.err);
    ++node.starts;
    has_children_ = true;
    sink_.info(node.spec.cmd.label, "process started with pid [" + std::to_string(p.pid) + "]");
    return true;
  } catch (const LaunchError& e) {
    sink_.error(node.spec.cmd.label, e.what());
    return false;
  }
}

void Supervisor::wait_for_events() {
  std::vector<pollfd> fds;
  std::vector<std::pair<Managed*, Stream>> owners;
  fds.push_back({signals_.fd(), POLLIN, 0});
  owners.emplace_back(nullptr, Stream::kStdout);
  for (Managed& node : nodes_) {
    if (node.out.valid()) {
      fds.push_back({node.out.get(), POLLIN, 0});
      owners.emplace_back(&node, Stream::kStdout);
    }
    if (node.err.valid()) {
      fds.push_back({node.err.get(), POLLIN, 0});
      owners.emplace_back(&node, Stream::kStderr);
    }
  }
  const int n = ::poll(fds.data(), fds.size(), poll_timeout_ms());
  if (n <= 0) {
    return;  // timeout or EINTR: the caller's timers and reaping run next anyway
  }
  for (size_t i = 1; i < fds.size(); ++i) {
    if ((fds[i].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
      read_stream(*owners[i].first, owners[i].second, false);
    }
  }
  if ((fds[0].revents & POLLIN) != 0) {
    for (const int s : signals_.drain()) {
      if (s != SIGCHLD) {
        on_launcher_signal(s);
      }
    }
  }
}

int Supervisor::poll_timeout_ms() const {
  std::optional<Clock::time_point> next = stage_deadline_;
  auto consider = [&next](const std::optional<Clock::time_point>& t) {
    if (t && (!next || *t < *next)) {
      next = t;
    }
  };
  if (stage_ == Stage::kRunning) {
    consider(timeout_at_);
    for (const Managed& node : nodes_) {
      consider(node.respawn_at);
    }
  }
  if (!next) {
    return -1;
  }
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(*next - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left, 0, 60'000));
}

void Supervisor::on_launcher_signal(int signo) {
  if (stage_ == Stage::kRunning) {
    outcome_.launcher_signal(signo);
    begin_shutdown(std::string("received ") + signal_name(signo));
    return;
  }
  // A second Ctrl-C during the shutdown: the user does not want to wait, go one step further.
  sink_.warn("launch", std::string("received ") + signal_name(signo) +
                           " again during shutdown, escalating now");
  escalate();
}

void Supervisor::read_stream(Managed& node, Stream stream, bool until_drained) {
  UniqueFd& fd = stream == Stream::kStdout ? node.out : node.err;
  LineBuffer& buf = stream == Stream::kStdout ? node.out_buf : node.err_buf;
  const auto sink = [&](std::string_view line) {
    sink_.child_line(node.spec.cmd.label, stream, node.spec.desc.output, line);
  };
  std::string chunk(kReadChunk, '\0');
  for (int i = 0; fd.valid() && (until_drained || i < kMaxReadsPerWakeup); ++i) {
    const ssize_t n = ::read(fd.get(), chunk.data(), chunk.size());
    if (n > 0) {
      buf.feed(std::string_view(chunk.data(), static_cast<size_t>(n)), sink);
      sink_.flush();
      continue;
    }
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n == 0 || errno != EAGAIN) {
      buf.flush(sink);  // end of stream: a last line without '\n' still goes out whole
      sink_.flush();
      fd.reset();
    }
    return;
  }
}

void Supervisor::drain(Managed& node) {
  read_stream(node, Stream::kStdout, true);
  read_stream(node, Stream::kStderr, true);
}

void Supervisor::reap() {
  for (;;) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      for (Managed& node : nodes_) {
        if (node.pid == pid) {
          on_node_exit(node, status);
        }
      }
      continue;  // not a node: an orphaned descendant we adopted as subreaper
    }
    if (pid < 0 && errno == EINTR) {
      continue;
    }
    has_children_ = pid == 0;
    return;
  }
}

void Supervisor::on_node_exit(Managed& node, int status) {
  drain(node);  // its last words come before the news of its death
  const std::string& label = node.spec.cmd.label;
  const pid_t pid = node.pid;
  node.pid = -1;
  node.last_status = status;
  node.died_by_signal = node.died_by_signal || WIFSIGNALED(status);
  if (!group_exists(node.pgid)) {
    node.pgid = -1;  // never signal a group id that could be reused
  }
  const bool stopped_by_us =
      stage_ != Stage::kRunning && WIFSIGNALED(status) &&
      (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM || WTERMSIG(status) == SIGKILL);
  if (status_code(status) == 0) {
    sink_.info(label, "process has finished cleanly [pid " + std::to_string(pid) + "]");
  } else if (stopped_by_us) {
    sink_.info(label, "process stopped by the launcher's " +
                          std::string(signal_name(WTERMSIG(status))) + " [pid " +
                          std::to_string(pid) + "]");
  } else {
    sink_.error(label, "process has died [pid " + std::to_string(pid) + ", " +
                           describe_status(status) + ", cmd '" + format_command(node.spec.cmd) +
                           "']");
  }
  if (stage_ != Stage::kRunning) {
    return;
  }
  const NodeDescription& d = node.spec.desc;
  if (d.on_exit_shutdown) {
    outcome_.trigger_exited(label, status);
    begin_shutdown("process[" + label + "] exited and has on_exit: shutdown");
    return;
  }
  const int retries = node.starts - 1;
  const bool respawn = d.respawn && (d.respawn_max_retries < 0 || retries < d.respawn_max_retries);
  outcome_.node_died(label, status, respawn);
  if (respawn) {
    node.respawn_at = Clock::now() + seconds(d.respawn_delay_s);
    sink_.info(label, "respawning in " + format_seconds(d.respawn_delay_s) + " s");
  } else if (d.respawn) {
    sink_.warn(label, "not respawning: respawn_max_retries (" +
                          std::to_string(d.respawn_max_retries) + ") reached");
  }
}

void Supervisor::handle_timers() {
  const Clock::time_point now = Clock::now();
  if (stage_ == Stage::kRunning && timeout_at_ && now >= *timeout_at_) {
    outcome_.timed_out();
    begin_shutdown("--timeout of " + format_seconds(*options_.timeout_s) + " s expired");
  }
  if (stage_ == Stage::kRunning) {
    for (Managed& node : nodes_) {
      if (node.respawn_at && now >= *node.respawn_at) {
        node.respawn_at.reset();
        if (!start(node)) {
          outcome_.start_failed(node.spec.cmd.label);
          begin_shutdown("a process could not be respawned");
          return;
        }
      }
    }
  }
  if (stage_ != Stage::kRunning && stage_deadline_ && now >= *stage_deadline_) {
    escalate();
  }
}

void Supervisor::begin_shutdown(const std::string& why) {
  if (stage_ != Stage::kRunning) {
    return;
  }
  sink_.info("launch", "shutting down: " + why);
  stage_ = Stage::kSigint;
  for (Managed& node : nodes_) {
    node.respawn_at.reset();
  }
  stage_deadline_ = Clock::now() + seconds(options_.sigterm_timeout_s);
  signal_all(SIGINT, true);
}

void Supervisor::escalate() {
  const Clock::time_point now = Clock::now();
  if (stage_ == Stage::kSigint || stage_ == Stage::kSigterm) {
    const bool to_term = stage_ == Stage::kSigint;
    const int signo = to_term ? SIGTERM : SIGKILL;
    const double waited = to_term ? options_.sigterm_timeout_s : options_.sigkill_timeout_s;
    for (const Managed& node : nodes_) {
      if (group_exists(node.pgid)) {
        outcome_.escalated(node.spec.cmd.label, signo);
        sink_.warn("launch", "process[" + node.spec.cmd.label + "] failed to terminate " +
                                 format_seconds(waited) + " seconds after receiving '" +
                                 signal_name(to_term ? SIGINT : SIGTERM) + "', escalating to '" +
                                 signal_name(signo) + "'");
      }
    }
    stage_ = to_term ? Stage::kSigterm : Stage::kSigkill;
    stage_deadline_ = to_term ? now + seconds(options_.sigkill_timeout_s) : now + kSigkillRepeat;
    signal_all(signo, false);
    return;
  }
  // SIGKILL cannot be ignored, but a process in uninterruptible sleep dies late and its
  // children may be reparented to us meanwhile: repeat until nothing is left.
  stage_deadline_ = now + kSigkillRepeat;
  signal_all(SIGKILL, false);
}

// Signals each node's whole process group (its helpers too) and every direct child (orphans
// adopted from a dead node, which may sit in another group). After SIGINT and SIGTERM a
// SIGCONT follows so that a stopped (SIGSTOP) process can act on them.
void Supervisor::signal_all(int signo, bool announce) {
  for (Managed& node : nodes_) {
    if (!group_exists(node.pgid)) {
      node.pgid = -1;
      continue;
    }
    if (announce) {
      sink_.info("launch", std::string("sending signal '") + signal_name(signo) + "' to process[" +
                               node.spec.cmd.label + "]");
    }
    ::kill(-node.pgid, signo);
    if (signo != SIGKILL) {
      ::kill(-node.pgid, SIGCONT);
    }
  }
  for (const pid_t pid : children_of(::getpid())) {
    ::kill(pid, signo);
    if (signo != SIGKILL) {
      ::kill(pid, SIGCONT);
    }
  }
}

bool Supervisor::nothing_left_running() const {
  return std::all_of(nodes_.begin(), nodes_.end(),
                     [](const Managed& n) { return n.pid < 0 && !n.respawn_at; });
}

void Supervisor::finish() {
  bool fastdds_signalled = false;
  for (Managed& node : nodes_) {
    drain(node);
    node.out.reset();
    node.err.reset();
    const auto& dds = node.spec.desc.dds;
    fastdds_signalled = fastdds_signalled || (node.died_by_signal && dds != "cyclonedds");
    const std::string last =
        node.last_status ? describe_status(*node.last_status) : std::string("never exited");
    sink_.info("launch", "summary: process[" + node.spec.cmd.label + "] started " +
                             std::to_string(node.starts) + "x, last " + last);
  }
  if (fastdds_signalled && options_.shm_clean) {
    clean_fastdds_shm();
  }
  sink_.info("launch", "exit status " + std::to_string(outcome_.exit_status()) + ": " +
                           outcome_.explanation());
}

// A Fast DDS process killed by a signal leaves /dev/shm/fastrtps_* behind; eProsima's tool
// removes exactly the files whose owner is gone (their lock is free), so running Fast DDS
// processes elsewhere on the machine are not disturbed.
void Supervisor::clean_fastdds_shm() {
  ChildCommand cmd{"fastdds-shm-clean", {"fastdds", "shm", "clean"}, {}};
  SpawnedProcess p;
  try {
    p = spawn_process(cmd);
  } catch (const LaunchError& e) {
    sink_.warn("launch", std::string("cannot clean Fast DDS shared memory (install Debian's "
                                     "fastdds-tools): ") +
                             e.what());
    return;
  }
  constexpr auto kLimit = std::chrono::seconds(20);
  const Clock::time_point give_up = Clock::now() + kLimit;
  std::string output;
  char buf[4096];
  while (p.out.valid() && Clock::now() < give_up) {
    pollfd fd{p.out.get(), POLLIN, 0};
    ::poll(&fd, 1, 200);
    const ssize_t n = ::read(p.out.get(), buf, sizeof buf);
    if (n > 0) {
      output.append(buf, static_cast<size_t>(n));
    } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
      p.out.reset();
    }
  }
  if (p.out.valid()) {
    ::kill(p.pid, SIGKILL);
  }
  int status = 0;
  while (::waitpid(p.pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::replace(output.begin(), output.end(), '\n', ' ');
  if (status_code(status) == 0) {
    sink_.info("launch",
               "a process that may use Fast DDS died by a signal; fastdds shm clean: " + output);
  } else {
    sink_.warn("launch", "fastdds shm clean failed (" + describe_status(status) + "): " + output);
  }
}

}  // namespace vtt::launch
