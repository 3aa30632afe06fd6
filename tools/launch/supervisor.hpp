#pragma once
// Runs the node processes of a launch: starts them, forwards their output line by line,
// respawns them, and shuts everything down ROS 2 style (SIGINT, then SIGTERM, then SIGKILL),
// reaping every descendant so nothing is left behind.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "launch/command_line.hpp"
#include "launch/launch_description.hpp"
#include "launch/line_buffer.hpp"
#include "launch/output_sink.hpp"
#include "launch/run_outcome.hpp"
#include "launch/signal_pipe.hpp"
#include "launch/unique_fd.hpp"

namespace vtt::launch {

/// Timing and clean-up knobs of a launch (ROS 2's sigterm_timeout / sigkill_timeout).
struct SupervisorOptions {
  double sigterm_timeout_s = 5.0;   ///< seconds from SIGINT to SIGTERM
  double sigkill_timeout_s = 5.0;   ///< seconds from SIGTERM to SIGKILL
  std::optional<double> timeout_s;  ///< shut down after this many seconds (tests)
  bool shm_clean = true;  ///< run `fastdds shm clean` after a Fast DDS node died by a signal
};

/// A node and the command that starts it.
struct NodeSpec {
  NodeDescription desc;
  ChildCommand cmd;
};

/// Supervises one launch. Single-threaded: one poll(2) loop over the children's pipes and a
/// self-pipe for signals. Makes the launcher a child subreaper, so descendants orphaned by a
/// node's death are reparented to it and reaped too.
class Supervisor {
 public:
  Supervisor(std::vector<NodeSpec> nodes, SupervisorOptions options, OutputSink& sink);

  /// Runs the launch to its end; returns the launcher's exit status (see RunOutcome).
  int run();

 private:
  using Clock = std::chrono::steady_clock;
  enum class Stage { kRunning, kSigint, kSigterm, kSigkill };

  struct Managed {
    NodeSpec spec;
    pid_t pid = -1;   ///< the running process, -1 when none
    pid_t pgid = -1;  ///< its process group, kept after its death while members remain
    UniqueFd out;
    UniqueFd err;
    LineBuffer out_buf;
    LineBuffer err_buf;
    int starts = 0;
    std::optional<Clock::time_point> respawn_at;
    std::optional<int> last_status;  ///< waitpid status of the last death
    bool died_by_signal = false;     ///< any instance ever did (for the shm clean-up)
  };

  bool start(Managed& node);
  void wait_for_events();
  [[nodiscard]] int poll_timeout_ms() const;
  void on_launcher_signal(int signo);
  void read_stream(Managed& node, Stream stream, bool until_drained);
  void drain(Managed& node);
  void reap();
  void on_node_exit(Managed& node, int status);
  void handle_timers();
  void begin_shutdown(const std::string& why);
  void escalate();
  void signal_all(int signo, bool announce);
  [[nodiscard]] bool nothing_left_running() const;
  void finish();
  void clean_fastdds_shm();

  std::vector<Managed> nodes_;
  SupervisorOptions options_;
  OutputSink& sink_;
  SignalPipe signals_;
  RunOutcome outcome_;
  Stage stage_ = Stage::kRunning;
  std::optional<Clock::time_point> stage_deadline_;
  std::optional<Clock::time_point> timeout_at_;
  bool has_children_ = false;
};

}  // namespace vtt::launch
