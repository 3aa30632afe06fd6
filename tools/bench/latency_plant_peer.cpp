#include "latency_plant_peer.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "core/plant/polyline_tube.hpp"
#include "latency_clock.hpp"
#include "node/tube_message.hpp"
#include "node/wire_time.hpp"

namespace vtt::bench {

namespace {

dds::QosProfile with_deadline(dds::QosProfile qos, std::int64_t period_ns) {
  qos.deadline = std::chrono::nanoseconds(period_ns);
  return qos;
}

msg::Interval wire(const Interval& i) { return {i.lower(), i.upper()}; }

plant::PolylineTubeSpec tube_spec(double length_m) {
  plant::PolylineTubeSpec spec;
  spec.waypoints = {{0.0, 0.0}, {length_m, 0.0}};
  return spec;
}

}  // namespace

PlantPeer::PlantPeer(const PeerSettings& settings)
    : settings_(settings),
      epoch_ns_(node::wall_clock_ns()),
      period_ns_(node::seconds_to_ns(settings.period_s)),
      plant_(Eigen::Vector3d::Zero(),
             plant::DisturbanceSource(settings.scenario.disturbance,
                                      plant::DisturbanceMode::kUniform, settings.seed),
             0.0),
      sensor_(
          {settings.scenario.sensor.x, settings.scenario.sensor.y, settings.scenario.sensor.theta},
          settings.seed + 1),
      qos_(dds::load_qos_profiles(settings.qos_file)),
      participant_(settings.participant),
      pose_(participant_.create_writer<msg::StateEnclosure>(
          "/vtt/pose", with_deadline(qos_.at("pose"), period_ns_))) {
  if (settings_.simulate) publish_tube();
  dds::ReaderEvents events;
  events.deadline_missed = [this](const dds::CountStatus&) {
    const std::lock_guard lock(mutex_);
    if (counting_) ++result_.deadline_events;
  };
  command_.emplace(participant_.create_reader<msg::Command>(
      "/vtt/cmd", with_deadline(qos_.at("command"), period_ns_),
      [this](const msg::Command& c, const dds::SampleInfo&) { on_command(c); }, std::move(events)));
  status_.emplace(participant_.create_reader<msg::DiagnosticArray>(
      "/diagnostics", qos_.at("status"),
      [this](const msg::DiagnosticArray& a, const dds::SampleInfo&) { on_status(a); }));
  if (!settings_.paired_echo_prefix.empty()) {
    const std::string& prefix = settings_.paired_echo_prefix;
    paired_pose_.emplace(participant_.create_writer<msg::StateEnclosure>(
        prefix + "/pose", with_deadline(qos_.at("pose"), period_ns_)));
    paired_command_.emplace(participant_.create_reader<msg::Command>(
        prefix + "/cmd", with_deadline(qos_.at("command"), period_ns_),
        [this](const msg::Command& c, const dds::SampleInfo&) { on_paired_command(c); }));
  }
}

PlantPeer::~PlantPeer() {
  paired_command_.reset();
  status_.reset();
  command_.reset();
}

void PlantPeer::publish_tube() {
  const plant::PolylineTubeSpec spec = tube_spec(settings_.tube_length_m);
  Tube tube = plant::make_polyline_tube(spec);
  tube.plan_id = 1;
  Scenario s = settings_.scenario;
  s.workspace << Interval(-2.0, settings_.tube_length_m + 2.0), Interval(-2.0, 2.0);
  s.obstacles.clear();
  s.initial = tube.boxes.front().state;
  s.goal = plant::goal_at_end(spec, 0.25);
  tube_.emplace(participant_.create_writer<msg::Tube>("/vtt/tube", qos_.at("tube")));
  tube_->write(node::tube_message(s, tube, node::time_from_ns(epoch_ns_), "map"));
}

void PlantPeer::send_pose(bool counted) {
  msg::StateEnclosure m;
  {
    const std::lock_guard lock(mutex_);
    const std::int64_t now = node::wall_clock_ns();
    const double t = static_cast<double>(now - epoch_ns_) * 1e-9;
    if (settings_.simulate && t > plant_.time()) plant_.advance_to(t);
    const StateBox b = sensor_.measure(plant_.state());
    m.header = {node::time_from_ns(now), "map"};
    m.seq = ++seq_;
    m.box = {wire(b(0)), wire(b(1)), wire(b(2))};
    // Poses older than a second will not be answered any more: a miss if counted.
    for (auto it = pending_.begin(); it != pending_.end() && it->first < now - 1'000'000'000;) {
      settle(it->second, true);
      it = pending_.erase(it);
    }
    std::int64_t index = -1;
    if (counted) {
      index = static_cast<std::int64_t>(result_.poses++);
      missed_.push_back(0);
    }
    pending_[now] = {steady_ns(), index};
  }
  pose_.write(m);
}

void PlantPeer::send_paired_pose(bool counted) {
  msg::StateEnclosure m;
  {
    const std::lock_guard lock(mutex_);
    const std::int64_t now = node::wall_clock_ns();
    m.header = {node::time_from_ns(now), "map"};
    m.seq = ++seq_;
    m.box = {{-0.01, 0.01}, {-0.01, 0.01}, {-0.01, 0.01}};  // the echo does not read it
    for (auto it = paired_pending_.begin();
         it != paired_pending_.end() && it->first < now - 1'000'000'000;) {
      if (it->second.counted) ++result_.paired_misses;
      it = paired_pending_.erase(it);
    }
    if (counted) ++result_.paired_poses;
    paired_pending_[now] = {steady_ns(), counted};
  }
  paired_pose_->write(m);
}

void PlantPeer::on_paired_command(const msg::Command& c) {
  const std::int64_t received = steady_ns();
  const std::int64_t received_wall = node::wall_clock_ns();
  const std::int64_t start = node::to_ns(c.start);
  const std::lock_guard lock(mutex_);
  const auto it = paired_pending_.find(start - period_ns_);
  if (it == paired_pending_.end()) return;
  ++paired_answers_;
  if (it->second.counted) {
    result_.paired_latency_us.push_back(static_cast<double>(received - it->second.sent_steady_ns) *
                                        1e-3);
    if (received_wall >= start) ++result_.paired_misses;
  }
  paired_pending_.erase(it);
}

void PlantPeer::on_command(const msg::Command& c) {
  const std::int64_t received = steady_ns();
  const std::int64_t received_wall = node::wall_clock_ns();
  const std::int64_t start = node::to_ns(c.start);
  const std::lock_guard lock(mutex_);
  result_.enclosure_steps = c.enclosure.size();
  if (settings_.simulate) {
    const plant::PlantCommand pc{c.v, c.u, static_cast<double>(start - epoch_ns_) * 1e-9,
                                 static_cast<double>(node::to_ns(c.horizon)) * 1e-9};
    if (!plant_.submit(pc) && counting_) ++result_.refused_by_plant;
  }
  const auto it = pending_.find(start - period_ns_);
  if (it == pending_.end()) {
    if (counting_) ++result_.unmatched;
    return;
  }
  ++answers_;
  if (it->second.index >= 0) {
    result_.latency_us.push_back(static_cast<double>(received - it->second.sent_steady_ns) * 1e-3);
  }
  settle(it->second, received_wall >= start);
  pending_.erase(it);
}

void PlantPeer::settle(const Pending& p, bool miss) {
  if (p.index < 0) return;
  if (miss) {
    ++result_.misses;
    missed_.at(static_cast<std::size_t>(p.index)) = 1;
    result_.missed_sent_ns.push_back(p.sent_steady_ns);
  } else {
    ++result_.answered;
  }
}

void PlantPeer::on_status(const msg::DiagnosticArray& a) {
  const std::lock_guard lock(mutex_);
  if (!counting_) return;
  for (const msg::DiagnosticStatus& s : a.status) {
    for (const msg::KeyValue& kv : s.values) {
      if (kv.key == "last_cycle_us") result_.tracker_cycle_us.push_back(std::stod(kv.value));
    }
  }
}

bool PlantPeer::answered_since(std::uint64_t answers, std::uint64_t paired_answers) {
  const std::lock_guard lock(mutex_);
  return answers_ > answers && (!paired_pose_ || paired_answers_ > paired_answers);
}

bool PlantPeer::wait_for_answer(double timeout_s) {
  std::uint64_t before = 0;
  std::uint64_t paired_before = 0;
  {
    const std::lock_guard lock(mutex_);
    before = answers_;
    paired_before = paired_answers_;
  }
  const auto period = std::chrono::nanoseconds(period_ns_);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  auto next = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < end) {
    send_pose(false);
    if (paired_pose_) {
      std::this_thread::sleep_until(next + period / 2);
      send_paired_pose(false);
    }
    next += period;
    std::this_thread::sleep_until(next);
    if (answered_since(before, paired_before)) return true;
  }
  return false;
}

PeerResult PlantPeer::run(double warmup_s, double duration_s,
                          const std::function<void(double)>& each_second) {
  {
    const std::lock_guard lock(mutex_);
    result_ = {};
    missed_.clear();
  }
  const auto period = std::chrono::nanoseconds(period_ns_);
  const auto start = std::chrono::steady_clock::now();
  const auto measure_from = start + std::chrono::duration<double>(warmup_s);
  const auto end = measure_from + std::chrono::duration<double>(duration_s);
  auto next = start;
  auto next_report = measure_from + std::chrono::seconds(1);
  for (auto now = start; now < end; now = std::chrono::steady_clock::now()) {
    const bool counted = now >= measure_from;
    if (counted) {
      const std::lock_guard lock(mutex_);
      counting_ = true;
    }
    send_pose(counted);
    if (paired_pose_) {
      // Half a period later: the tracker's answer (well under half a period: BENCHMARKS.md,
      // "Paired ping-pong") is long in, the echo's does not delay the next pose.
      std::this_thread::sleep_until(next + period / 2);
      send_paired_pose(counted);
    }
    if (now >= next_report && each_second) {
      each_second(std::chrono::duration<double>(now - measure_from).count());
      next_report += std::chrono::seconds(1);
    }
    // Absolute schedule: a late wake-up does not shift the following poses; one more than a
    // period late is not caught up with a burst (the tracker would answer only the newest).
    next += period;
    if (const auto t = std::chrono::steady_clock::now(); t > next) {
      if (counted) ++result_.late_wakeups;
      next = t;
    }
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(5 * period);  // the last answers
  const std::lock_guard lock(mutex_);
  counting_ = false;
  for (const auto& [stamp, p] : pending_) settle(p, true);
  pending_.clear();
  for (const auto& [stamp, p] : paired_pending_) result_.paired_misses += p.counted ? 1 : 0;
  paired_pending_.clear();
  std::uint64_t run = 0;
  for (const char m : missed_) {
    run = m != 0 ? run + 1 : 0;
    result_.longest_miss_run = std::max(result_.longest_miss_run, run);
  }
  result_.distance_m = plant_.state()(0);
  return result_;
}

}  // namespace vtt::bench
