#include "tracker/tracker_loop.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>
#include <stdexcept>

#include "core/tracking/scenario_settings.hpp"
#include "node/tracker_interface.hpp"
#include "node/wire_time.hpp"
#include "tracker/tracker_messages.hpp"

namespace vtt::tracker_node {

namespace {

NodeSettings with_scenario(NodeSettings s, const Scenario& scenario) {
  tracking::apply_scenario(scenario, s.tracker);
  s.tracker.uncertain_prefix = true;  // the plant may refuse a late command
  return s;
}

}  // namespace

TrackerLoop::TrackerLoop(const NodeSettings& settings, const Scenario& scenario)
    : settings_(with_scenario(settings, scenario)) {
  tracking::check_tracker_settings(settings_.tracker);
}

std::string TrackerLoop::on_tube(const msg::Tube& m) {
  if (tracker_ && m.plan_id == plan_id_) return "tube " + std::to_string(m.plan_id) + " again";
  Tube tube;
  StateBox goal;
  try {
    tube = tube_from_message(m);
    goal = goal_from_message(m);
  } catch (const std::invalid_argument& e) {
    ++counters_.tubes_refused;
    last_refusal_ = std::string("malformed: ") + e.what();
    return "refused tube " + std::to_string(m.plan_id) + ": " + last_refusal_;
  }
  if (!tracker_) {
    tracker_.emplace(settings_.tracker, std::move(tube), goal);
    goal_ = goal;
    located_ = false;
    plan_id_ = m.plan_id;
    state_ = "tube received, waiting for a pose";
    return "tube " + std::to_string(m.plan_id) + ": " + std::to_string(m.boxes.size()) + " boxes";
  }
  if (!pose_) {
    ++counters_.tubes_refused;
    last_refusal_ = "no pose yet to check that the robot is inside it";
    return "refused tube " + std::to_string(m.plan_id) + ": " + last_refusal_;
  }
  const auto refusal = tracker_->replace_tube(std::move(tube), goal, box_from_message(pose_->box));
  if (refusal) {
    ++counters_.tubes_refused;
    last_refusal_ = *refusal;
    return "refused tube " + std::to_string(m.plan_id) + " (keeping " + std::to_string(plan_id_) +
           "): " + *refusal;
  }
  plan_id_ = m.plan_id;
  goal_ = goal;
  located_ = true;  // replace_tube searched the whole new tube
  return "switched to tube " + std::to_string(m.plan_id);
}

void TrackerLoop::on_pose(const msg::StateEnclosure& pose, std::int64_t now_ns) {
  pose_ = pose;
  pose_received_ns_ = now_ns;
  deadline_missed_ = false;
  deadline_warned_ = false;
}

void TrackerLoop::on_pose_deadline_missed() {
  ++counters_.pose_deadline_misses;
  // Before the first pose there is no stream that could have fallen silent.
  if (pose_) deadline_missed_ = true;
}

void TrackerLoop::warn_deadline_missed(TickOutput& out) {
  if (!deadline_missed_ || deadline_warned_ || arrived()) return;
  deadline_warned_ = true;
  out.warnings.push_back("pose deadline missed: no pose for more than " +
                         std::to_string(settings_.pose_deadline_s) + " s (" +
                         std::to_string(counters_.pose_deadline_misses) + " misses so far)");
}

void TrackerLoop::restart_after_arrival(TickOutput& out) {
  // A pose clear of the goal after the arrival: a new plant, or the robot was moved to a new
  // start. A new core tracker on the same tube, as a tracker that has just started: it knows no
  // command in force (restart_unknown_command_s) and searches the whole tube for the robot.
  tracker_.emplace(settings_.tracker, Tube(tracker_->tube()), goal_);
  located_ = false;
  out.log.push_back(
      "a pose clear of the goal after the arrival (a new plant or a new start): "
      "tracking the tube again");
}

void TrackerLoop::locate_first_pose(const StateBox& pose, TickOutput& out) {
  located_ = true;
  // replace_tube with the tracker's own tube: one search of the whole tube; the tracker is new,
  // so nothing else it holds (spline, commands in force) is lost.
  const auto refusal = tracker_->replace_tube(Tube(tracker_->tube()), goal_, pose);
  if (refusal) {
    out.warnings.push_back("first pose not located in the tube (" + *refusal +
                           "): searching from its first box");
  } else {
    out.log.push_back("first pose located by a search of the whole tube");
  }
}

bool TrackerLoop::pose_in_time(std::int64_t now_ns) const {
  if (!pose_) return false;
  const std::int64_t period = node::seconds_to_ns(settings_.tracker.control_period_s);
  const std::int64_t lead = node::seconds_to_ns(settings_.min_lead_s);
  return now_ns + lead <= node::to_ns(pose_->header.stamp) + period;
}

TickOutput TrackerLoop::tick(std::int64_t now_ns) {
  TickOutput out;
  if (!tracker_ || !pose_) return out;
  warn_deadline_missed(out);
  if (now_ns - pose_received_ns_ > node::seconds_to_ns(settings_.pose_timeout_s)) {
    if (!timed_out_) {
      timed_out_ = true;
      ++counters_.pose_timeouts;
      // After the goal the plant is expected to fall silent (it exits): said, not warned.
      if (arrived()) {
        out.log.push_back("no pose since the goal was reached: the plant has finished");
      } else {
        state_ = "no pose for " + std::to_string(settings_.pose_timeout_s) +
                 " s: not commanding (the plant brakes)";
        out.warnings.push_back(state_);
      }
    }
    return out;
  }
  if (processed_any_ && pose_->seq == processed_seq_) return out;
  if (timed_out_) out.log.push_back("poses are back: commanding again");
  timed_out_ = false;
  processed_any_ = true;
  processed_seq_ = pose_->seq;
  const std::int64_t t_p = node::to_ns(pose_->header.stamp);
  const std::int64_t period = node::seconds_to_ns(settings_.tracker.control_period_s);
  const std::int64_t lead = node::seconds_to_ns(settings_.min_lead_s);
  const std::int64_t t_s = std::max({t_p + period, now_ns + lead, last_start_ns_ + 1});
  StateBox pose;
  try {
    pose = box_from_message(pose_->box);
  } catch (const std::invalid_argument& e) {
    out.warnings.push_back(std::string("malformed pose ignored: ") + e.what());
    return out;
  }
  // Only a pose clear of the goal is a new start: at the goal, a pose box that sticks out of it
  // (the sensor's error) is the same robot standing there.
  if (arrived() && is_empty(intersect(pose, goal_))) restart_after_arrival(out);
  if (!located_) locate_first_pose(pose, out);
  const auto c0 = std::chrono::steady_clock::now();
  tracking::CycleReport r = tracker_->cycle(pose, t_p, t_s);
  counters_.last_cycle_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - c0).count();
  state_ = tracking::to_string(r.status);
  if (!r.reason.empty() && r.status != tracking::CycleStatus::kTracking) {
    state_ += ": " + r.reason;
  }
  if (r.command) {
    out.command = command_message(*r.command, t_s, now_ns, plan_id_, settings_.frame_id);
    last_start_ns_ = t_s;
    ++counters_.commands;
  }
  if (r.status == tracking::CycleStatus::kArrived) out.log.push_back("goal reached: stopped");
  if (r.status == tracking::CycleStatus::kModelViolation) out.warnings.push_back(state_);
  markers_due_ = CycleMarkers{std::move(r), pose, now_ns};
  return out;
}

std::optional<msg::MarkerArray> TrackerLoop::take_markers() {
  if (!markers_due_ || !tracker_) return std::nullopt;
  const CycleMarkers m = std::move(*markers_due_);
  markers_due_.reset();
  return tracker_markers(m.report, m.pose, *tracker_, m.stamp_ns, settings_.frame_id);
}

msg::DiagnosticArray TrackerLoop::status(const std::string& node_name,
                                         std::int64_t stamp_ns) const {
  namespace k = status_key;
  msg::DiagnosticStatus s;
  s.name = node_name;
  s.hardware_id = "vtt tracker";
  s.message = state_;
  auto add = [&s](std::string key, std::string value) {
    s.values.push_back({std::move(key), std::move(value)});
  };
  add(std::string(k::kState), state_);
  add(std::string(k::kPlanId), std::to_string(plan_id_));
  add(std::string(k::kArrived), arrived() ? "true" : "false");
  add(std::string(k::kCommands), std::to_string(counters_.commands));
  add(std::string(k::kPoseDeadlineMisses), std::to_string(counters_.pose_deadline_misses));
  add(std::string(k::kPoseTimeouts), std::to_string(counters_.pose_timeouts));
  add(std::string(k::kTubesRefused), std::to_string(counters_.tubes_refused));
  add(std::string(k::kLastRefusal), last_refusal_);
  add(std::string(k::kLastCycleUs), std::to_string(counters_.last_cycle_us));
  bool troubled = timed_out_ && !arrived();  // silence after the goal: the plant has finished
  if (tracker_) {
    const tracking::TrackerCounters& c = tracker_->counters();
    add(std::string(k::kCycles), std::to_string(c.cycles));
    for (int l = 0; l < tracking::kFallbackLevels; ++l) {
      add(std::string(k::kFailuresPrefix) + std::to_string(l),
          std::to_string(c.validation_failures[static_cast<std::size_t>(l)]));
    }
    for (int l = 0; l <= tracking::kFallbackLevels; ++l) {
      add(std::string(k::kByLevelPrefix) + std::to_string(l),
          std::to_string(c.commands_by_level[static_cast<std::size_t>(l)]));
    }
    add(std::string(k::kModelViolations), std::to_string(c.model_violations));
    add(std::string(k::kMonitorRestarts), std::to_string(c.monitor_restarts));
    troubled = troubled || tracker_->halted();
  }
  add(std::string(k::kHalted), tracker_ && tracker_->halted() ? "true" : "false");
  // A violated assumption is an error: the proof no longer holds and the robot was stopped.
  s.level = tracker_ && tracker_->halted() ? msg::DiagnosticStatus::kError
            : troubled                     ? msg::DiagnosticStatus::kWarn
                                           : msg::DiagnosticStatus::kOk;
  msg::DiagnosticArray a;
  a.header.stamp = node::time_from_ns(stamp_ns);
  a.status.push_back(std::move(s));
  return a;
}

}  // namespace vtt::tracker_node
