#pragma once
// The rogue tests' observer: a DDS participant in the test process that records what the real
// processes publish (the tubes, the ground truth, the commands, every node's status) so the test
// can tell whether a component is still alive and publishing and whether the robot stayed in
// the real tube. It publishes nothing.
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "demo_monitor/run_record.hpp"
#include "node/plant_interface.hpp"
#include "node/wire_time.hpp"

namespace vtt::rogue::testing {

/// How much of each stream has been seen so far.
struct Counts {
  std::size_t truth = 0;
  std::size_t poses = 0;
  std::size_t commands = 0;
  std::map<std::string, std::size_t> status;  ///< DiagnosticArrays per node status name
};

class SystemWatch {
 public:
  SystemWatch(const dds::ParticipantOptions& options, const std::string& qos_file)
      : qos_(dds::load_qos_profiles(qos_file)), participant_(options) {
    using node::to_ns;
    tube_.emplace(participant_.create_reader<msg::Tube>(
        "/vtt/tube", qos_.at("tube"), [this](const msg::Tube& t, const dds::SampleInfo&) {
          const std::lock_guard lock(mutex_);
          tubes_.push_back(t);
        }));
    truth_.emplace(participant_.create_reader<msg::StateStamped>(
        plant_node::kGroundTruthTopic, qos_.at("default"),
        [this](const msg::StateStamped& s, const dds::SampleInfo&) {
          const std::lock_guard lock(mutex_);
          truth_samples_.push_back({to_ns(s.header.stamp), s.x, s.y, s.theta});
        }));
    pose_.emplace(participant_.create_reader<msg::StateEnclosure>(
        plant_node::kPoseTopic, qos_.at("pose"),
        [this](const msg::StateEnclosure&, const dds::SampleInfo&) {
          const std::lock_guard lock(mutex_);
          ++counts_.poses;
        }));
    command_.emplace(participant_.create_reader<msg::Command>(
        plant_node::kCommandTopic, qos_.at("command"),
        [this](const msg::Command& c, const dds::SampleInfo&) {
          const std::lock_guard lock(mutex_);
          commands_.push_back(c);
        }));
    status_.emplace(participant_.create_reader<msg::DiagnosticArray>(
        plant_node::kDiagnosticsTopic, qos_.at("status"),
        [this](const msg::DiagnosticArray& a, const dds::SampleInfo&) {
          const std::lock_guard lock(mutex_);
          for (const msg::DiagnosticStatus& s : a.status) {
            status_by_name_[s.name] = s;
            ++counts_.status[s.name];
          }
        }));
  }
  ~SystemWatch() {
    status_.reset();
    command_.reset();
    pose_.reset();
    truth_.reset();
    tube_.reset();
  }
  SystemWatch(const SystemWatch&) = delete;
  SystemWatch& operator=(const SystemWatch&) = delete;

  /// Every tube received, in arrival order (the rogue's own included).
  std::vector<msg::Tube> tubes() const {
    const std::lock_guard lock(mutex_);
    return tubes_;
  }
  std::vector<demo::TruthSample> truth() const {
    const std::lock_guard lock(mutex_);
    return truth_samples_;
  }
  /// Every command seen on /vtt/cmd (the rogue's own included).
  std::vector<msg::Command> commands() const {
    const std::lock_guard lock(mutex_);
    return commands_;
  }
  Counts counts() const {
    const std::lock_guard lock(mutex_);
    Counts c = counts_;
    c.truth = truth_samples_.size();
    c.commands = commands_.size();
    return c;
  }
  /// The newest status named `node` ("/tracker", "/plant"), if any arrived.
  std::optional<msg::DiagnosticStatus> status(const std::string& node) const {
    const std::lock_guard lock(mutex_);
    const auto it = status_by_name_.find(node);
    if (it == status_by_name_.end()) return std::nullopt;
    return it->second;
  }
  /// A value of the newest status of `node`, "" if absent.
  std::string value(const std::string& node, std::string_view key) const {
    const auto s = status(node);
    if (!s) return "";
    return demo::status_value(*s, key).value_or("");
  }
  std::uint64_t count(const std::string& node, std::string_view key) const {
    const auto s = status(node);
    return s ? demo::status_count(*s, key) : 0;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<msg::Tube> tubes_;
  std::vector<demo::TruthSample> truth_samples_;
  std::vector<msg::Command> commands_;
  std::map<std::string, msg::DiagnosticStatus> status_by_name_;
  Counts counts_;
  dds::QosProfiles qos_;
  dds::Participant participant_;
  std::optional<dds::Reader<msg::Tube>> tube_;
  std::optional<dds::Reader<msg::StateStamped>> truth_;
  std::optional<dds::Reader<msg::StateEnclosure>> pose_;
  std::optional<dds::Reader<msg::Command>> command_;
  std::optional<dds::Reader<msg::DiagnosticArray>> status_;
};

}  // namespace vtt::rogue::testing
