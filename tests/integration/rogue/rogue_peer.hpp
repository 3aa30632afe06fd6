#pragma once
// The rogue publisher: a DDS participant in the test process that writes on the real /vtt/tube
// and /vtt/cmd topics with the QoS the real planner and tracker use, so the real tracker and
// plant match it like any other writer.
#include <chrono>
#include <optional>
#include <string>

#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "node/plant_interface.hpp"

namespace vtt::rogue::testing {

class RoguePeer {
 public:
  /// `command_deadline`: offered on /vtt/cmd; must not exceed the plant's requested deadline
  /// (config/plant.yaml command_deadline_s), else DDS does not match the writer.
  RoguePeer(const dds::ParticipantOptions& options, const std::string& qos_file,
            std::chrono::nanoseconds command_deadline)
      : qos_(dds::load_qos_profiles(qos_file)), participant_(options) {
    tube_.emplace(participant_.create_writer<msg::Tube>("/vtt/tube", qos_.at("tube")));
    dds::QosProfile command_qos = qos_.at("command");
    command_qos.deadline = command_deadline;
    command_.emplace(
        participant_.create_writer<msg::Command>(plant_node::kCommandTopic, command_qos));
  }
  ~RoguePeer() {
    command_.reset();
    tube_.reset();
  }
  RoguePeer(const RoguePeer&) = delete;
  RoguePeer& operator=(const RoguePeer&) = delete;

  void send(const msg::Tube& t) { tube_->write(t); }
  void send(const msg::Command& c) { command_->write(c); }
  /// Remote readers matched: the tracker (and the watch) on the tube, the plant on commands.
  int tube_readers() const { return tube_->matched_count(); }
  int command_readers() const { return command_->matched_count(); }

 private:
  dds::QosProfiles qos_;
  dds::Participant participant_;
  std::optional<dds::Writer<msg::Tube>> tube_;
  std::optional<dds::Writer<msg::Command>> command_;
};

}  // namespace vtt::rogue::testing
