#pragma once
// What the fault tests observe besides the demo monitor's record: every command on /vtt/cmd
// with its arrival time and plan id, every tube by plan id (a restarted planner publishes a new
// one), and the history of every node's status, so that a test can say what the plant and the
// tracker reported before and after a fault. It can also write on /vtt/cmd, to deliver late a
// command the tracker computed earlier (a stale command); the writer is created only then,
// because a second command writer would hide the tracker's death from the plant.
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "dds/messages/standard.hpp"
#include "dds/messages/vtt_msgs.hpp"
#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"

namespace vtt::faults {

struct SeenCommand {
  std::int64_t arrival_ns = 0;  ///< system clock when the probe received it
  msg::Command command;
};

struct SeenStatus {
  std::int64_t arrival_ns = 0;
  msg::DiagnosticStatus status;
};

class FaultProbe {
 public:
  /// Creates the participant and the readers. Throws like vtt::dds::Participant.
  FaultProbe(const dds::ParticipantOptions& participant, const std::string& qos_file);
  ~FaultProbe();
  FaultProbe(const FaultProbe&) = delete;
  FaultProbe& operator=(const FaultProbe&) = delete;

  std::vector<SeenCommand> commands() const;
  /// Every tube received, by plan id.
  std::map<std::uint64_t, msg::Tube> tubes() const;
  /// The statuses of the node whose status name ends in `/role` ("plant", "tracker"), oldest
  /// first.
  std::vector<SeenStatus> statuses(const std::string& role) const;
  /// The newest status of that node, if any.
  std::optional<msg::DiagnosticStatus> last_status(const std::string& role) const;

  /// Creates the probe's writer on /vtt/cmd (the tracker's QoS), so that discovery is over when
  /// deliver() is called. It is a second command writer: the plant then learns of the tracker's
  /// death only from its command deadline.
  void open_command_writer();
  /// Readers matched by the writer (the plant's, the monitor's, the probe's own).
  [[nodiscard]] int command_readers() const;
  /// Writes `c` with the writer of open_command_writer().
  void deliver(const msg::Command& c);

 private:
  mutable std::mutex mutex_;
  std::vector<SeenCommand> commands_;
  std::map<std::uint64_t, msg::Tube> tubes_;
  std::vector<SeenStatus> statuses_;
  dds::QosProfiles qos_;
  dds::Participant participant_;
  std::optional<dds::Writer<msg::Command>> writer_;
  struct Readers;
  std::unique_ptr<Readers> readers_;  // last: destroyed first, no callback during teardown
};

/// The integer value of `key` in a status (0 when absent or not a number).
std::uint64_t count_in(const msg::DiagnosticStatus& s, const std::string& key);

}  // namespace vtt::faults
