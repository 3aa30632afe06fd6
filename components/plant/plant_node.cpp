#include "plant/plant_node.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ostream>
#include <sstream>
#include <thread>
#include <utility>

#include "core/interval/box.hpp"
#include "dds/transport/qos_profiles.hpp"
#include "dds/transport/vendor_status.hpp"
#include "node/plant_interface.hpp"
#include "node/wire_time.hpp"

namespace vtt::plant_node {

namespace {

using dds::TopicNaming;

dds::QosProfile with_deadline(dds::QosProfile qos, double period_s) {
  qos.deadline = std::chrono::nanoseconds(node::seconds_to_ns(period_s));
  return qos;
}

/// The ground-truth profile if the QoS file has one, else ROS 2's default (reliable, depth 10).
const dds::QosProfile& truth_qos(const dds::QosProfiles& qos) {
  return qos.contains("ground_truth") ? qos.at("ground_truth") : qos.at("default");
}

msg::StateEnclosure enclosure_message(const StateBox& box, std::int64_t stamp_ns,
                                      const std::string& frame, std::uint64_t seq) {
  msg::StateEnclosure m;
  m.header = {node::time_from_ns(stamp_ns), frame};
  m.seq = seq;
  m.box.x = {box(0).lower(), box(0).upper()};
  m.box.y = {box(1).lower(), box(1).upper()};
  m.box.theta = {box(2).lower(), box(2).upper()};
  return m;
}

msg::PoseStamped midpoint_message(const StateBox& box, const msg::Header& header) {
  msg::PoseStamped p;
  p.header = header;
  const Eigen::Vector3d c = mid(box);
  p.pose.position = {c[0], c[1], 0.0};
  p.pose.orientation = {0.0, 0.0, std::sin(c[2] / 2.0), std::cos(c[2] / 2.0)};
  return p;
}

/// Next time of a periodic task: one period on, or one period after now if it fell behind
/// (a late tick is not repeated in a burst).
std::int64_t next_tick(std::int64_t due, std::int64_t now, std::int64_t period) {
  due += period;
  return due <= now ? now + period : due;
}

}  // namespace

PlantNode::PlantNode(const dds::ParticipantOptions& participant,
                     const config::NodeIdentity& identity, const PlantSettings& settings,
                     const Scenario& scenario)
    : settings_(settings),
      node_name_(identity.fully_qualified_name()),
      epoch_ns_(node::wall_clock_ns()),
      controller_(controller_settings(scenario, settings), epoch_ns_),
      qos_(dds::load_qos_profiles(settings.qos_file)),
      participant_(participant),
      graph_(participant_),
      pose_(participant_.create_writer<msg::StateEnclosure>(
          identity.dds_topic(kPoseTopic), with_deadline(qos_.at("pose"), settings.pose_period_s),
          {}, TopicNaming::kRaw)),
      midpoint_(participant_.create_writer<msg::PoseStamped>(
          identity.dds_topic(kPoseMidpointTopic), qos_.at("default"), {}, TopicNaming::kRaw)),
      truth_(participant_.create_writer<msg::StateStamped>(identity.dds_topic(kGroundTruthTopic),
                                                           truth_qos(qos_), {}, TopicNaming::kRaw)),
      status_(participant_.create_writer<msg::DiagnosticArray>(
          identity.dds_topic(kDiagnosticsTopic), qos_.at("status"), {}, TopicNaming::kRaw)) {
  graph_.add(pose_);
  graph_.add(midpoint_);
  graph_.add(truth_);
  graph_.add(status_);
  dds::ReaderEvents events;
  events.deadline_missed = [this](const dds::CountStatus&) {
    on_silence(Silence::kDeadlineMissed);
  };
  events.liveliness_changed = [this](const dds::LivelinessChangedStatus& s) {
    if (s.alive_count == 0) on_silence(Silence::kTrackerGone);
  };
  events.matched = [this](const dds::MatchedStatus& s) {
    if (s.current_count == 0) on_silence(Silence::kTrackerGone);
  };
  events.rejected = [this](const dds::RejectedSample& r) {
    const std::lock_guard lock(mutex_);
    controller_.on_malformed_command(r.reason);
  };
  events.incompatible_qos = [this](const dds::IncompatibleQosStatus& s) {
    const std::lock_guard lock(mutex_);
    qos_problem_ = "a command writer with incompatible QoS (" + s.policy +
                   ") cannot be matched: its deadline must not exceed command_deadline_s";
  };
  command_.emplace(participant_.create_reader<msg::Command>(
      identity.dds_topic(kCommandTopic),
      with_deadline(qos_.at("command"), settings.command_deadline_s),
      [this](const msg::Command& c, const dds::SampleInfo&) { on_command(c); }, std::move(events),
      TopicNaming::kRaw));
  graph_.add(*command_);
  subscribe_tube(identity);
}

PlantNode::~PlantNode() {
  command_.reset();
  tube_.reset();
}

void PlantNode::subscribe_tube(const config::NodeIdentity& identity) {
  dds::ReaderEvents events;
  events.rejected = [this](const dds::RejectedSample& r) {
    const std::lock_guard lock(mutex_);
    controller_.on_malformed_tube(r.reason);
  };
  tube_.emplace(participant_.create_reader<msg::Tube>(
      identity.dds_topic(kTubeTopic), qos_.at("tube"),
      [this](const msg::Tube& t, const dds::SampleInfo&) {
        // Outside the lock: only the controller's settings are read (a tube may be large).
        PreparedTube prepared = controller_.prepare_tube(t);
        const std::lock_guard lock(mutex_);
        const std::int64_t now = node::wall_clock_ns();
        if (!t.boxes.empty() && std::isfinite(t.boxes.back().time.upper)) {
          const double twice_s = 2.0 * std::max(0.0, t.boxes.back().time.upper);
          tube_run_limit_ns_ = std::max(tube_run_limit_ns_, now + node::seconds_to_ns(twice_s));
        }
        controller_.on_tube(std::move(prepared), now);
      },
      std::move(events), TopicNaming::kRaw));
  graph_.add(*tube_);
}

std::int64_t PlantNode::tube_run_limit() {
  const std::lock_guard lock(mutex_);
  return tube_run_limit_ns_;
}

void PlantNode::on_command(const msg::Command& command) {
  const std::lock_guard lock(mutex_);
  controller_.on_command(command, node::wall_clock_ns());
}

void PlantNode::on_silence(Silence cause) {
  const std::lock_guard lock(mutex_);
  controller_.on_silence(cause, node::wall_clock_ns());
}

void PlantNode::print_events(std::ostream& out, std::ostream& err) {
  std::vector<PlantEvent> events;
  std::string qos_problem;
  {
    const std::lock_guard lock(mutex_);
    events = controller_.take_events();
    qos_problem = std::exchange(qos_problem_, {});
  }
  for (const PlantEvent& e : events) (e.warning ? err : out) << e.text << std::endl;
  if (!qos_problem.empty()) err << "error: " << qos_problem << std::endl;
}

void PlantNode::publish_status(std::int64_t now_ns) {
  msg::DiagnosticArray status;
  {
    const std::lock_guard lock(mutex_);
    status = make_plant_status(controller_, node_name_, counts_, now_ns, epoch_ns_);
  }
  timed_write(status_, dds::with_vendor(std::move(status), participant_.vendor()));
}

template <class T>
void PlantNode::timed_write(dds::Writer<T>& writer, const T& sample) {
  const std::int64_t begin = node::wall_clock_ns();
  writer.write(sample);
  const std::int64_t took = node::wall_clock_ns() - begin;
  const std::lock_guard lock(mutex_);
  if (took > counts_.max_write_ns) {
    counts_.max_write_ns = took;
    counts_.max_write_topic = writer.dds_topic();
  }
}

bool PlantNode::tick(std::int64_t now, Schedule& due) {
  std::optional<msg::StateStamped> truth;
  std::optional<msg::StateEnclosure> pose;
  StateBox pose_box;
  bool goal = false;
  {
    const std::lock_guard lock(mutex_);
    controller_.advance(now);
    const std::int64_t t = controller_.time_ns();
    if (now >= due.truth) {
      const Eigen::Vector3d& x = controller_.true_state();
      truth = msg::StateStamped{{node::time_from_ns(t), settings_.frame_id}, x[0], x[1], x[2]};
      ++counts_.ground_truth;
      due.truth = next_tick(due.truth, now, due.truth_period);
    }
    if (now >= due.pose) {
      counts_.max_pose_lateness_ns = std::max(counts_.max_pose_lateness_ns, now - due.pose);
      pose_box = controller_.measure();
      // Published once there is a tube to check commands against: the tracker commands on each
      // pose, and before the tube reaches the plant every command would be refused (the tube
      // may reach the tracker first: BENCHMARKS.md, "Figures behind code comments").
      if (controller_.tube_check().has_tube()) {
        pose = enclosure_message(pose_box, t, settings_.frame_id, ++counts_.poses);
      }
      due.pose = next_tick(due.pose, now, due.pose_period);
    }
    goal = controller_.goal_reached();
  }
  if (truth) timed_write(truth_, *truth);
  if (pose) {
    timed_write(pose_, *pose);
    timed_write(midpoint_, midpoint_message(pose_box, pose->header));
  }
  if (now >= due.status) {
    publish_status(now);
    due.status = next_tick(due.status, now, due.status_period);
  }
  return goal;
}

std::string PlantNode::timing_text() {
  const std::lock_guard lock(mutex_);
  std::ostringstream os;
  os.precision(3);
  const CheckCost& cost = controller_.tube_check().cost();
  os << "worst pose delay " << static_cast<double>(counts_.max_pose_lateness_ns) * 1e-6
     << " ms, slowest write " << static_cast<double>(counts_.max_write_ns) * 1e-6 << " ms ("
     << counts_.max_write_topic << "), " << cost.count << " commands re-validated against the tube"
     << " (mean "
     << (cost.count > 0
             ? static_cast<double>(cost.total_ns) * 1e-3 / static_cast<double>(cost.count)
             : 0.0)
     << " us, max " << static_cast<double>(cost.max_ns) * 1e-3 << " us)";
  return os.str();
}

int PlantNode::run(const std::atomic<bool>& stop, std::ostream& out, std::ostream& err) {
  // From now, not from the epoch: creating the endpoints took time that is no pose delay.
  const std::int64_t first = node::wall_clock_ns();
  Schedule due{first,
               first,
               first,
               node::seconds_to_ns(settings_.ground_truth_period_s),
               node::seconds_to_ns(settings_.pose_period_s),
               node::seconds_to_ns(settings_.status_period_s)};
  const std::int64_t give_up = first + node::seconds_to_ns(settings_.max_run_time_s);
  std::int64_t linger_until = -1;
  {
    const std::lock_guard lock(mutex_);
    const Eigen::Vector3d& x = controller_.true_state();
    out << "plant ready: " << dds::to_string(participant_.vendor()) << " domain "
        << participant_.domain_id() << ", pose every " << settings_.pose_period_s
        << " s, true start (" << x.transpose() << ") [debug]" << std::endl;
  }
  while (!stop.load()) {
    const std::int64_t now = node::wall_clock_ns();
    const bool goal = tick(now, due);
    print_events(out, err);
    const bool waits = settings_.after_goal == PlantSettings::AfterGoal::kWait;
    if (goal && linger_until < 0) {
      linger_until = now + node::seconds_to_ns(settings_.linger_s);
      publish_status(now);
    }
    if (!goal) linger_until = -1;  // a new goal (after_goal: wait)
    if (goal && !waits && now >= linger_until) {
      publish_status(now);
      out << "goal reached: exiting with status 0 (" << timing_text() << ")" << std::endl;
      return kExitGoalReached;
    }
    if (!goal && !waits && now >= give_up && now >= tube_run_limit()) {
      publish_status(now);
      err << "error: goal not reached within max_run_time_s = " << settings_.max_run_time_s
          << " s (or twice the tube's duration after it arrived): exiting with status 1"
          << std::endl;
      return kExitGoalNotReached;
    }
    const std::int64_t wake = std::min({due.truth, due.pose, due.status});
    const std::int64_t nap = std::clamp<std::int64_t>(wake - node::wall_clock_ns(), 0, 10'000'000);
    std::this_thread::sleep_for(std::chrono::nanoseconds(nap));
  }
  publish_status(node::wall_clock_ns());
  out << "shutdown requested: exiting with status 0 (" << timing_text() << ")" << std::endl;
  return 0;
}

}  // namespace vtt::plant_node
