#include "tracker/tracker_node.hpp"

#include <chrono>
#include <ostream>
#include <utility>

#include "plant/ros_time.hpp"
#include "tracker/tracker_topics.hpp"

namespace vtt::tracker_node {

namespace {

using dds::TopicNaming;

dds::QosProfile with_deadline(dds::QosProfile qos, double period_s) {
  qos.deadline = std::chrono::nanoseconds(plant_node::seconds_to_ns(period_s));
  return qos;
}

}  // namespace

TrackerNode::TrackerNode(const dds::ParticipantOptions& participant,
                         const config::NodeIdentity& identity, const NodeSettings& settings,
                         const Scenario& scenario)
    : settings_(settings),
      node_name_(identity.fully_qualified_name()),
      loop_(settings, scenario, plant_node::wall_clock_ns()),
      intake_(settings.frame_id, scenario),
      qos_(dds::load_qos_profiles(settings.qos_file)),
      participant_(participant),
      graph_(participant_),
      command_(participant_.create_writer<msg::Command>(
          identity.dds_topic(kCommandTopic),
          with_deadline(qos_.at("command"), settings.tracker.control_period_s), {},
          TopicNaming::kRaw)),
      markers_(participant_.create_writer<msg::MarkerArray>(
          identity.dds_topic(kMarkersTopic), qos_.at("markers"), {}, TopicNaming::kRaw)),
      status_(participant_.create_writer<msg::DiagnosticArray>(
          identity.dds_topic(kDiagnosticsTopic), qos_.at("status"), {}, TopicNaming::kRaw)) {
  graph_.add(command_);
  graph_.add(markers_);
  graph_.add(status_);
  dds::ReaderEvents tube_events;
  tube_events.rejected = [this](const dds::RejectedSample& r) {
    const std::lock_guard lock(mutex_);
    pending_.push_back(intake_.refuse("(malformed, dropped by the transport)", r.reason));
  };
  tube_.emplace(participant_.create_reader<msg::Tube>(
      identity.dds_topic(kTubeTopic), qos_.at("tube"),
      [this](const msg::Tube& t, const dds::SampleInfo&) {
        const std::lock_guard lock(mutex_);
        const auto refusal = intake_.check(t);
        pending_.push_back(refusal ? intake_.refuse(std::to_string(t.plan_id), *refusal)
                                   : loop_.on_tube(t));
      },
      std::move(tube_events), TopicNaming::kRaw));
  dds::ReaderEvents events;
  events.deadline_missed = [this](const dds::CountStatus&) {
    const std::lock_guard lock(mutex_);
    loop_.on_pose_deadline_missed();
  };
  pose_.emplace(participant_.create_reader<msg::StateEnclosure>(
      identity.dds_topic(kPoseTopic), with_deadline(qos_.at("pose"), settings.pose_deadline_s),
      [this](const msg::StateEnclosure& p, const dds::SampleInfo&) {
        {
          const std::lock_guard lock(mutex_);
          loop_.on_pose(p, plant_node::wall_clock_ns());
          pose_arrived_ = true;
        }
        wake_.notify_one();
      },
      std::move(events), TopicNaming::kRaw));
  graph_.add(*tube_);
  graph_.add(*pose_);
}

TrackerNode::~TrackerNode() {
  pose_.reset();
  tube_.reset();
}

msg::DiagnosticArray TrackerNode::status(std::int64_t now_ns) const {
  msg::DiagnosticArray a = loop_.status(node_name_, now_ns);
  intake_.add_status(a.status.front());
  return a;
}

void TrackerNode::wait_for_pose() {
  // Woken by the pose callback, so a command leaves as soon as its pose is in (polling every
  // millisecond cost ~0.5 ms of pose-to-command latency, BENCHMARKS.md); the timeout keeps the
  // loop's own clock (timeouts, status) and the stop flag, set from a signal handler, in view.
  std::unique_lock lock(mutex_);
  wake_.wait_for(lock, std::chrono::milliseconds(1), [this] { return pose_arrived_; });
  pose_arrived_ = false;
}

int TrackerNode::run(const std::atomic<bool>& stop, std::ostream& out, std::ostream& err) {
  const std::int64_t start = plant_node::wall_clock_ns();
  const std::int64_t status_period = plant_node::seconds_to_ns(settings_.status_period_s);
  const std::int64_t give_up = settings_.max_run_time_s > 0.0
                                   ? start + plant_node::seconds_to_ns(settings_.max_run_time_s)
                                   : -1;
  std::int64_t next_status = start;
  out << "tracker ready: " << dds::to_string(participant_.vendor()) << " domain "
      << participant_.domain_id() << ", control period " << settings_.tracker.control_period_s
      << " s, horizon " << settings_.tracker.horizon_s << " s" << std::endl;
  while (!stop.load()) {
    const std::int64_t now = plant_node::wall_clock_ns();
    TickOutput tick;
    std::vector<std::string> log;
    std::optional<msg::DiagnosticArray> status;
    {
      const std::lock_guard lock(mutex_);
      tick = loop_.tick(now);
      log = std::exchange(pending_, {});
      if (now >= next_status) {
        status = this->status(now);
        next_status = now + status_period;
      }
    }
    if (tick.command) command_.write(*tick.command);
    if (tick.markers) markers_.write(*tick.markers);
    if (status) status_.write(*status);
    for (const std::string& l : log) out << l << std::endl;
    for (const std::string& l : tick.log) out << l << std::endl;
    for (const std::string& l : tick.warnings) err << "warning: " << l << std::endl;
    if (give_up > 0 && now >= give_up) {
      const std::lock_guard lock(mutex_);
      status_.write(this->status(now));
      out << "max_run_time_s reached (" << loop_.state_text() << ")" << std::endl;
      return loop_.arrived() ? 0 : 1;
    }
    wait_for_pose();
  }
  {
    const std::lock_guard lock(mutex_);
    status_.write(this->status(plant_node::wall_clock_ns()));
  }
  out << "shutdown requested: exiting with status 0" << std::endl;
  return 0;
}

}  // namespace vtt::tracker_node
