#pragma once
// The test's side of the plant's topics: it plays the tracker (publishes commands on the real
// /vtt/cmd topic) and watches the pose, the ground truth and the status, on a real DDS
// participant in the test process.
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "dds/transport/participant.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "node/plant_interface.hpp"
#include "node/wire_time.hpp"

namespace vtt::plant_node::testing {

struct Truth {
  std::int64_t stamp_ns;
  double x, y, theta;
};

class PlantPeer {
 public:
  PlantPeer(dds::Vendor vendor, int domain, const std::string& vendor_xml,
            const std::string& qos_file)
      : qos_(dds::load_qos_profiles(qos_file)),
        participant_({vendor, domain, "plant_test_peer", "/", vendor_xml}) {
    dds::QosProfile command_qos = qos_.at("command");
    command_qos.deadline = std::chrono::milliseconds(100);  // offered: <= the plant's request
    command_.emplace(participant_.create_writer<msg::Command>(kCommandTopic, command_qos));
    tube_.emplace(participant_.create_writer<msg::Tube>(kTubeTopic, qos_.at("tube")));
    truth_.emplace(participant_.create_reader<msg::StateStamped>(
        kGroundTruthTopic, qos_.at("default"),
        [this](const msg::StateStamped& s, const dds::SampleInfo&) {
          const std::lock_guard lock(mutex_);
          truths_.push_back({node::to_ns(s.header.stamp), s.x, s.y, s.theta});
        }));
    pose_.emplace(participant_.create_reader<msg::StateEnclosure>(
        kPoseTopic, qos_.at("pose"), [this](const msg::StateEnclosure& e, const dds::SampleInfo&) {
          const std::lock_guard lock(mutex_);
          poses_.push_back(e);
        }));
    status_.emplace(participant_.create_reader<msg::DiagnosticArray>(
        kDiagnosticsTopic, qos_.at("status"),
        [this](const msg::DiagnosticArray& a, const dds::SampleInfo&) {
          const std::lock_guard lock(mutex_);
          for (const auto& s : a.status) {
            if (s.name == "/plant") status_value_ = s;
          }
        }));
  }

  /// Writes a command once the plant's command reader has matched this writer (up to 10 s):
  /// commands are best effort (config/qos/vtt.yaml), so one written before the match is lost.
  void send(const msg::Command& c) {
    if (!command_matched_) {
      command_matched_ = wait_until([this] { return command_->matched_count() >= 1; }, 10);
    }
    command_->write(c);
  }
  /// Publishes a tube as the planner does (reliable, transient local: a plant that starts later
  /// still gets it).
  void send_tube(const msg::Tube& t) { tube_->write(t); }
  /// Deletes the command writer, as a tracker that exits does.
  void drop_command_writer() {
    command_.reset();
    command_matched_ = false;
  }

  std::vector<Truth> truths() const {
    const std::lock_guard lock(mutex_);
    return truths_;
  }
  std::vector<msg::StateEnclosure> poses() const {
    const std::lock_guard lock(mutex_);
    return poses_;
  }
  std::optional<msg::DiagnosticStatus> status() const {
    const std::lock_guard lock(mutex_);
    return status_value_;
  }
  /// A status value, "" if absent.
  std::string value(const std::string& key) const {
    const auto s = status();
    if (!s) return "";
    for (const auto& kv : s->values) {
      if (kv.key == key) return kv.value;
    }
    return "";
  }
  std::uint64_t count(const std::string& key) const {
    const std::string v = value(key);
    return v.empty() ? 0 : std::stoull(v);
  }

  /// Polls `condition` every 10 ms until it holds or `timeout_s` passes.
  static bool wait_until(const std::function<bool()>& condition, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!condition()) {
      if (std::chrono::steady_clock::now() > end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<Truth> truths_;
  std::vector<msg::StateEnclosure> poses_;
  std::optional<msg::DiagnosticStatus> status_value_;
  bool command_matched_ = false;  // send(): the plant's command reader has matched once
  dds::QosProfiles qos_;
  dds::Participant participant_;
  std::optional<dds::Writer<msg::Command>> command_;
  std::optional<dds::Writer<msg::Tube>> tube_;
  std::optional<dds::Reader<msg::StateStamped>> truth_;
  std::optional<dds::Reader<msg::StateEnclosure>> pose_;
  std::optional<dds::Reader<msg::DiagnosticArray>> status_;
};

/// One box over the reference scenario's workspace left of its first obstacle (x in [0, 2.4],
/// y in [0, 10], any heading the tests reach), frame "map": the plant's tube rules refuse
/// nothing that the timing and bounds tests send (their commands claim x in [0, 2.4], y in
/// [0, 10], theta in [-4, 4], and drive less than 2 m up from the start box).
inline msg::Tube open_tube(std::uint64_t plan_id = 1) {
  msg::Tube t;
  t.header.frame_id = "map";
  t.plan_id = plan_id;
  t.boxes.resize(1);
  t.boxes[0].time = {0.0, 1e6};
  t.boxes[0].state.x = {0.0, 2.4};
  t.boxes[0].state.y = {0.0, 10.0};
  t.boxes[0].state.theta = {-10.0, 10.0};
  return t;
}

/// A command starting `lead_ms` from now, valid for `horizon_ms`, stamped now, with an
/// enclosure covering its window (the edge validation requires one).
inline msg::Command command(std::uint64_t seq, double v, double u, std::int64_t lead_ms,
                            std::int64_t horizon_ms) {
  const std::int64_t now = node::wall_clock_ns();
  msg::Command c;
  c.header = {node::time_from_ns(now), "map"};
  c.seq = seq;
  c.v = v;
  c.u = u;
  const std::int64_t start = now + lead_ms * 1'000'000;
  c.start = node::time_from_ns(start < 0 ? 0 : start);
  c.horizon = node::duration_from_ns(horizon_ms * 1'000'000);
  // A little beyond the horizon: 0.3 (a double below 3/10) would not reach 300 ms exactly.
  c.enclosure.push_back(
      {{0.0, static_cast<double>(horizon_ms) * 1e-3 + 1e-6}, {{0, 2.4}, {0, 10}, {-4, 4}}});
  return c;
}

}  // namespace vtt::plant_node::testing
