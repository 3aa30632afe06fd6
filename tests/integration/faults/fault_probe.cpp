#include "fault_probe.hpp"

#include <chrono>

#include "demo_monitor/run_record.hpp"
#include "node/plant_interface.hpp"
#include "node/wire_time.hpp"

namespace vtt::faults {

namespace {

bool has_role(const std::string& name, const std::string& role) {
  const std::string tail = "/" + role;
  return name.size() >= tail.size() &&
         name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

struct FaultProbe::Readers {
  std::optional<dds::Reader<msg::Command>> command;
  std::optional<dds::Reader<msg::Tube>> tube;
  std::optional<dds::Reader<msg::DiagnosticArray>> status;
};

FaultProbe::FaultProbe(const dds::ParticipantOptions& participant, const std::string& qos_file)
    : qos_(dds::load_qos_profiles(qos_file)),
      participant_(participant),
      readers_(std::make_unique<Readers>()) {
  readers_->command.emplace(participant_.create_reader<msg::Command>(
      plant_node::kCommandTopic, qos_.at("command"),
      [this](const msg::Command& c, const dds::SampleInfo&) {
        const std::lock_guard lock(mutex_);
        commands_.push_back({node::wall_clock_ns(), c});
      }));
  readers_->tube.emplace(participant_.create_reader<msg::Tube>(
      "/vtt/tube", qos_.at("tube"), [this](const msg::Tube& t, const dds::SampleInfo&) {
        const std::lock_guard lock(mutex_);
        tubes_[t.plan_id] = t;
      }));
  readers_->status.emplace(participant_.create_reader<msg::DiagnosticArray>(
      plant_node::kDiagnosticsTopic, qos_.at("status"),
      [this](const msg::DiagnosticArray& a, const dds::SampleInfo&) {
        const std::lock_guard lock(mutex_);
        for (const msg::DiagnosticStatus& s : a.status) {
          statuses_.push_back({node::wall_clock_ns(), s});
        }
      }));
}

FaultProbe::~FaultProbe() {
  readers_.reset();
  writer_.reset();
}

std::vector<SeenCommand> FaultProbe::commands() const {
  const std::lock_guard lock(mutex_);
  return commands_;
}

std::map<std::uint64_t, msg::Tube> FaultProbe::tubes() const {
  const std::lock_guard lock(mutex_);
  return tubes_;
}

std::vector<SeenStatus> FaultProbe::statuses(const std::string& role) const {
  const std::lock_guard lock(mutex_);
  std::vector<SeenStatus> out;
  for (const SeenStatus& s : statuses_) {
    if (has_role(s.status.name, role)) out.push_back(s);
  }
  return out;
}

std::optional<msg::DiagnosticStatus> FaultProbe::last_status(const std::string& role) const {
  const std::lock_guard lock(mutex_);
  for (auto it = statuses_.rbegin(); it != statuses_.rend(); ++it) {
    if (has_role(it->status.name, role)) return it->status;
  }
  return std::nullopt;
}

void FaultProbe::open_command_writer() {
  dds::QosProfile qos = qos_.at("command");
  qos.deadline = std::chrono::milliseconds(20);  // what the tracker offers (its period)
  writer_.emplace(participant_.create_writer<msg::Command>(plant_node::kCommandTopic, qos));
}

int FaultProbe::command_readers() const { return writer_ ? writer_->matched_count() : 0; }

void FaultProbe::deliver(const msg::Command& c) { writer_.value().write(c); }

std::uint64_t count_in(const msg::DiagnosticStatus& s, const std::string& key) {
  return demo::status_count(s, key);
}

}  // namespace vtt::faults
