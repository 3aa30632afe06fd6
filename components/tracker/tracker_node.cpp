#include "tracker/tracker_node.hpp"

#include <chrono>
#include <ostream>
#include <thread>
#include <utility>

#include "dds/transport/vendor_status.hpp"
#include "node/tracker_interface.hpp"
#include "node/wire_time.hpp"

namespace vtt::tracker_node {

namespace {

using dds::TopicNaming;

dds::QosProfile with_deadline(dds::QosProfile qos, double period_s) {
  qos.deadline = std::chrono::nanoseconds(node::seconds_to_ns(period_s));
  return qos;
}

}  // namespace

TrackerNode::TrackerNode(const dds::ParticipantOptions& participant,
                         const config::NodeIdentity& identity, const NodeSettings& settings,
                         const Scenario& scenario)
    : settings_(settings),
      node_name_(identity.fully_qualified_name()),
      loop_(settings, scenario),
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
  events.error = [this](const std::string& what) {  // e.g. a failed take: said, not fatal
    const std::lock_guard lock(mutex_);
    pending_warnings_.push_back("pose reader: " + what);
  };
  pose_.emplace(participant_.create_reader<msg::StateEnclosure>(
      identity.dds_topic(kPoseTopic), with_deadline(qos_.at("pose"), settings.pose_deadline_s),
      [this](const msg::StateEnclosure& p, const dds::SampleInfo&) { on_pose(p); },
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
  return dds::with_vendor(std::move(a), participant_.vendor());
}

void TrackerNode::on_pose(const msg::StateEnclosure& pose) {
  std::unique_lock lock(mutex_);
  if (failure_) return;
  try {
    // One lock for both: run() cannot tick between them, so this pose's cycle runs here and
    // only here (tick() computes nothing twice for one pose). The command is the one the core
    // tracker's validated check passed, exactly as when run() made it. A late pose (one of a
    // burst after a stall of the machine or the plant) is left to run(), which acts on the newest
    // only: a cycle per stale pose here would delay the newest pose's command.
    const std::int64_t now = node::wall_clock_ns();
    loop_.on_pose(pose, now);
    if (!loop_.pose_in_time(now)) return;
    TickOutput tick = loop_.tick(now);
    keep_log(tick);
    send(lock, tick.command);
  } catch (const std::exception& e) {
    // As a failure in run()'s own cycle: the process exits 1 (the vendor thread must not see it).
    if (!lock.owns_lock()) lock.lock();
    failure_ = std::string("pose callback: ") + e.what();
  }
}

void TrackerNode::send(std::unique_lock<std::mutex>& loop_lock,
                       const std::optional<msg::Command>& command) {
  if (!command) return;
  // Hand over hand: whoever computed a command first writes it first (the pose callback and
  // run() may both compute), and the loop is not held while the vendor serialises and sends.
  const std::lock_guard write(write_mutex_);
  loop_lock.unlock();
  command_.write(*command);
}

void TrackerNode::keep_log(TickOutput& tick) {
  for (std::string& l : tick.log) pending_.push_back(std::move(l));
  for (std::string& l : tick.warnings) pending_warnings_.push_back(std::move(l));
}

int TrackerNode::run(const std::atomic<bool>& stop, std::ostream& out, std::ostream& err) {
  const std::int64_t start = node::wall_clock_ns();
  const std::int64_t status_period = node::seconds_to_ns(settings_.status_period_s);
  const std::int64_t give_up =
      settings_.max_run_time_s > 0.0 ? start + node::seconds_to_ns(settings_.max_run_time_s) : -1;
  std::int64_t next_status = start;
  out << "tracker ready: " << dds::to_string(participant_.vendor()) << " domain "
      << participant_.domain_id() << ", control period " << settings_.tracker.control_period_s
      << " s, horizon " << settings_.tracker.horizon_s << " s" << std::endl;
  while (!stop.load()) {
    const std::int64_t now = node::wall_clock_ns();
    std::vector<std::string> log;
    std::vector<std::string> warnings;
    std::optional<msg::MarkerArray> markers;
    std::optional<msg::DiagnosticArray> status;
    std::optional<std::string> failure;
    {
      std::unique_lock lock(mutex_);
      // Timeouts and warnings; a cycle only for a pose the callback could not use (it came
      // before the tube). Markers of the newest cycle, built after its command was sent.
      TickOutput tick = loop_.tick(now);
      keep_log(tick);
      markers = loop_.take_markers();
      log = std::exchange(pending_, {});
      warnings = std::exchange(pending_warnings_, {});
      failure = failure_;
      if (now >= next_status) {
        status = this->status(now);
        next_status = now + status_period;
      }
      send(lock, tick.command);
    }
    if (markers) markers_.write(*markers);
    if (status) status_.write(*status);
    for (const std::string& l : log) out << l << std::endl;
    for (const std::string& l : warnings) err << "warning: " << l << std::endl;
    if (failure) {
      err << "error: " << *failure << std::endl;
      return 1;
    }
    if (give_up > 0 && now >= give_up) {
      const std::lock_guard lock(mutex_);
      status_.write(this->status(now));
      out << "max_run_time_s reached (" << loop_.state_text() << ")" << std::endl;
      return loop_.arrived() ? 0 : 1;
    }
    // The loop's own clock: 1 ms bounds the delay of the pose timeout, markers and the stop
    // flag (set from a signal handler); commands for new poses do not wait for it.
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  {
    const std::lock_guard lock(mutex_);
    status_.write(this->status(node::wall_clock_ns()));
  }
  out << "shutdown requested: exiting with status 0" << std::endl;
  return 0;
}

}  // namespace vtt::tracker_node
