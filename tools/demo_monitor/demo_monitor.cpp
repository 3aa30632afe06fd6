#include "demo_monitor/demo_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "demo_monitor/node_status.hpp"
#include "node/plant_interface.hpp"
#include "node/wire_time.hpp"

namespace vtt::demo {

namespace {

using node::to_ns;

const dds::QosProfile& truth_qos(const dds::QosProfiles& qos) {
  return qos.contains("ground_truth") ? qos.at("ground_truth") : qos.at("default");
}

}  // namespace

struct DemoMonitor::Readers {
  std::optional<dds::Reader<msg::Tube>> tube;
  std::optional<dds::Reader<msg::StateStamped>> truth;
  std::optional<dds::Reader<msg::StateEnclosure>> pose;
  std::optional<dds::Reader<msg::Command>> command;
  std::optional<dds::Reader<msg::MarkerArray>> reference;
  std::optional<dds::Reader<msg::DiagnosticArray>> status;
  std::set<Point2> reference_seen;  // guarded by the monitor's mutex
};

std::string progress_line(const Progress& p) {
  std::ostringstream os;
  os.precision(1);
  os << std::fixed << "t " << p.elapsed_s << " s | ";
  if (p.boxes == 0) {
    os << "no tube yet";
  } else {
    os << "box " << (p.box ? std::to_string(*p.box + 1) : std::string("OUTSIDE")) << "/" << p.boxes;
  }
  os.precision(2);
  if (p.distance_to_goal_m) os << " | goal " << *p.distance_to_goal_m << " m";
  os << " | cmds " << p.commands_seen << " refused " << p.commands_refused << " | deadline misses "
     << p.deadline_misses;
  // Cycles that ended at each level of the fallback chain (0 nominal ... 3 safe stop, 4 none).
  if (!p.fallbacks.empty()) os << " | fallback levels 0-4: " << p.fallbacks;
  os << " | plant: " << (p.plant_state.empty() ? "-" : p.plant_state);
  if (p.truth_outside > 0) os << " | OUTSIDE THE TUBE: " << p.truth_outside << " samples";
  return os.str();
}

DemoMonitor::DemoMonitor(const MonitorOptions& options)
    : qos_(dds::load_qos_profiles(options.qos_file)),
      participant_(options.participant),
      readers_(std::make_unique<Readers>()) {
  Readers& r = *readers_;
  r.tube.emplace(participant_.create_reader<msg::Tube>(
      "/vtt/tube", qos_.at("tube"),
      [this](const msg::Tube& t, const dds::SampleInfo&) { on_tube(t); }));
  r.truth.emplace(participant_.create_reader<msg::StateStamped>(
      plant_node::kGroundTruthTopic, truth_qos(qos_),
      [this](const msg::StateStamped& s, const dds::SampleInfo&) { on_truth(s); }));
  r.pose.emplace(participant_.create_reader<msg::StateEnclosure>(
      plant_node::kPoseTopic, qos_.at("pose"),
      [this](const msg::StateEnclosure& e, const dds::SampleInfo&) {
        const std::lock_guard lock(mutex_);
        record_.pose_centres.push_back(
            {0.5 * (e.box.x.lower + e.box.x.upper), 0.5 * (e.box.y.lower + e.box.y.upper)});
      }));
  r.command.emplace(
      participant_.create_reader<msg::Command>(plant_node::kCommandTopic, qos_.at("command"),
                                               [this](const msg::Command&, const dds::SampleInfo&) {
                                                 const std::lock_guard lock(mutex_);
                                                 ++record_.commands_seen;
                                               }));
  r.reference.emplace(participant_.create_reader<msg::MarkerArray>(
      options.reference_topic, qos_.at("markers"),
      [this, ns = options.reference_ns, command_ns = options.command_ns](
          const msg::MarkerArray& m, const dds::SampleInfo&) { on_markers(m, ns, command_ns); }));
  r.status.emplace(participant_.create_reader<msg::DiagnosticArray>(
      plant_node::kDiagnosticsTopic, qos_.at("status"),
      [this](const msg::DiagnosticArray& a, const dds::SampleInfo&) { on_status(a); }));
}

DemoMonitor::~DemoMonitor() { readers_.reset(); }

void DemoMonitor::on_tube(const msg::Tube& t) {
  const std::lock_guard lock(mutex_);
  ++record_.tubes_received;
  record_.tube = t;
  live_.emplace(t);
  live_box_.reset();
  if (!record_.truth.empty()) {  // where the robot is now, without waiting for the next sample
    const TruthSample& x = record_.truth.back();
    live_box_ = live_->locate(x.x, x.y, x.theta).box;
  }
}

void DemoMonitor::on_truth(const msg::StateStamped& s) {
  const std::lock_guard lock(mutex_);
  const TruthSample sample{to_ns(s.header.stamp), s.x, s.y, s.theta};
  if (record_.first_motion_ns == 0 && !record_.truth.empty()) {
    const TruthSample& first = record_.truth.front();
    if (s.x != first.x || s.y != first.y || s.theta != first.theta) {
      record_.first_motion_ns = sample.stamp_ns;
    }
  }
  record_.truth.push_back(sample);
  record_.last_truth_ns = sample.stamp_ns;
  if (live_) {
    const Containment c = live_->locate(s.x, s.y, s.theta);
    live_box_ = c.box;
    if (!c.box) ++live_outside_;
  }
}

void DemoMonitor::on_markers(const msg::MarkerArray& m, const std::string& ns,
                             const std::string& command_ns) {
  if (!command_ns.empty() && std::none_of(m.markers.begin(), m.markers.end(), [&](const auto& k) {
        return k.action == msg::Marker::kAdd && k.ns == command_ns;
      })) {
    return;
  }
  const std::lock_guard lock(mutex_);
  for (const msg::Marker& marker : m.markers) {
    if (marker.action != msg::Marker::kAdd || marker.ns != ns) continue;
    std::vector<Point2> points;
    for (const msg::Point& p : marker.points) points.push_back({p.x, p.y});
    if (points.empty()) points.push_back({marker.pose.position.x, marker.pose.position.y});
    for (const Point2& p : points) {
      if (readers_->reference_seen.insert(p).second) record_.reference_points.push_back(p);
    }
  }
}

void DemoMonitor::on_status(const msg::DiagnosticArray& a) {
  const std::lock_guard lock(mutex_);
  for (const msg::DiagnosticStatus& s : a.status) record_.status[s.name] = s;
}

RunRecord DemoMonitor::snapshot() const {
  const std::lock_guard lock(mutex_);
  return record_;
}

bool DemoMonitor::goal_reached() const {
  const std::lock_guard lock(mutex_);
  const msg::DiagnosticStatus* plant = find_status(record_, NodeRole::kPlant);
  return plant != nullptr && status_value(*plant, plant_node::status_key::kGoalReached) == "true";
}

Progress DemoMonitor::progress() const {
  const std::lock_guard lock(mutex_);
  Progress p;
  p.truth_samples = record_.truth.size();
  if (!record_.truth.empty()) {
    p.elapsed_s =
        static_cast<double>(record_.last_truth_ns - record_.truth.front().stamp_ns) * 1e-9;
    if (record_.tube) {
      const TruthSample& last = record_.truth.back();
      p.distance_to_goal_m = distance_to_goal(record_.tube->goal, last.x, last.y);
    }
  }
  p.boxes = record_.tube ? record_.tube->boxes.size() : 0;
  p.box = live_box_;
  p.truth_outside = live_outside_;
  p.commands_seen = record_.commands_seen;
  const NodeCounters counters = node_counters(record_);
  p.commands_refused = counters.commands_refused;
  p.deadline_misses = counters.command_deadline_misses + counters.pose_deadline_misses;
  p.fallbacks = fallback_text(counters);
  p.plant_state = counters.plant_state;
  return p;
}

}  // namespace vtt::demo
