#include "core/tracking/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/interval/duration.hpp"

namespace vtt::tracking {

namespace {

Tube checked_tube(Tube tube) {
  if (tube.boxes.empty()) throw std::invalid_argument("tracker: the tube has no boxes");
  return tube;
}

const StateBox& checked_goal(const StateBox& goal) {
  if (is_empty(goal)) throw std::invalid_argument("tracker: the goal box is empty");
  return goal;
}

/// The validator's notion of "inside the tube" (pose or position) is the one authority: the
/// locator and the spline check use the same.
TrackerSettings checked_settings(const TrackerSettings& s) {
  check_tracker_settings(s);
  TrackerSettings out = s;
  out.locator.dims = s.validator.cover.dims;
  out.reference.dims = s.validator.cover.dims;
  return out;
}

}  // namespace

const char* to_string(CycleStatus s) noexcept {
  switch (s) {
    case CycleStatus::kTracking:
      return "tracking";
    case CycleStatus::kStopped:
      return "stopped";
    case CycleStatus::kArrived:
      return "arrived";
    case CycleStatus::kFinished:
      return "finished";
    case CycleStatus::kHolding:
      return "holding";
    case CycleStatus::kPrefixInvalid:
      return "prefix_invalid";
    case CycleStatus::kLost:
      return "lost";
    case CycleStatus::kModelViolation:
      return "model_violation";
    case CycleStatus::kHalted:
      return "halted";
  }
  return "unknown";
}

Tracker::Tracker(const TrackerSettings& settings, Tube tube, const StateBox& goal)
    : settings_(checked_settings(settings)),
      tube_(checked_tube(std::move(tube))),
      goal_(checked_goal(goal)),
      feedback_(settings_.feedback),
      planner_(settings_.reference, settings_.feedback),
      locator_(settings_.locator),
      validator_(settings_.validator),
      horizon_ns_(ns_floor(settings_.horizon_s)),
      stop_ns_(ns_floor(settings_.stop_horizon_s)) {
  for (double h : settings_.shorter_horizons_s) shorter_ns_.push_back(ns_floor(h));
}

double Tracker::spline_time(std::int64_t t_ns) const noexcept {
  return approx_seconds(t_ns - origin_ns_);
}

const Tracker::Sent* Tracker::in_force(std::int64_t t, bool left_limit) const {
  // The latest command started at t (strictly before t for the left limit) and not yet expired.
  for (auto it = sent_.rbegin(); it != sent_.rend(); ++it) {
    const bool started = left_limit ? it->start_ns < t : it->start_ns <= t;
    if (!started) continue;
    const bool alive = left_limit ? t <= it->end_ns : t < it->end_ns;
    return alive ? &*it : nullptr;
  }
  return nullptr;
}

void Tracker::build_prefix(std::int64_t t_p, std::int64_t t_s) {
  prefix_.clear();
  if (settings_.uncertain_prefix) {
    // Any command whose window meets [t_p, t_s] may be the one applied (a later one may have been
    // refused by the plant), or none (braked): one segment with the hull of their controls and 0.
    Interval v(0.0), u(0.0);
    for (const Sent& c : sent_) {
      if (c.start_ns < t_s && c.end_ns > t_p) {
        v = hull(v, Interval(c.v));
        u = hull(u, Interval(c.u));
      }
    }
    if (unknown_until_ns_ && t_p < *unknown_until_ns_) {
      v = hull(v, settings_.unknown_speed);
      u = hull(u, settings_.unknown_turn_rate);
    }
    if (t_s > t_p) prefix_.push_back(Segment::command(v, u, seconds_of_ns(t_s - t_p)));
    return;
  }
  // Cut [t_p, t_s] at every start and expiry of the commands sent; on each piece one command (or
  // none: braked) is in force.
  cuts_.assign(1, t_p);
  for (const Sent& s : sent_) {
    for (std::int64_t e : {s.start_ns, s.end_ns}) {
      if (e > t_p && e < t_s) cuts_.push_back(e);
    }
  }
  cuts_.push_back(t_s);
  std::sort(cuts_.begin(), cuts_.end());
  for (std::size_t k = 0; k + 1 < cuts_.size(); ++k) {
    const std::int64_t a = cuts_[k], b = cuts_[k + 1];
    if (!(b > a)) continue;
    const Sent* c = in_force(a, false);
    const Interval d = seconds_of_ns(b - a);
    prefix_.push_back(c != nullptr ? Segment::command(Interval(c->v), Interval(c->u), d)
                                   : Segment::brake(d));
  }
}

std::span<const TubeBox> Tracker::window(std::size_t lo_box, std::size_t hi_box) const {
  const std::size_t last = tube_.boxes.size() - 1;
  const std::size_t lo = lo_box > settings_.check_behind ? lo_box - settings_.check_behind : 0;
  const std::size_t hi = std::min(hi_box + settings_.check_ahead, last);
  return {tube_.boxes.data() + lo, hi - lo + 1};
}

bool Tracker::validate_prefix(const StateBox& pose, std::int64_t t_p, std::int64_t t_s,
                              StateBox& at_start) {
  build_prefix(t_p, t_s);
  const std::size_t here = locator_.current();
  const auto win = window(here, here + settings_.locator.window_ahead);
  at_start = pose;
  for (const Segment& seg : prefix_) {
    validator_.check(at_start, seg, win, check_);
    if (!check_.ok) return false;
    at_start = check_.end;
  }
  // Without a prefix (t_s == t_p) the pose itself must be in the tube.
  if (prefix_.empty()) return covered_by(pose, win, settings_.validator.cover);
  return true;
}

bool Tracker::try_command(const StateBox& e, std::int64_t t_s, double v, double u,
                          std::int64_t horizon_ns, std::size_t target, FallbackLevel level,
                          CycleReport& report) {
  const auto win = window(std::min(report.box, target), std::max(report.box, target));
  // Validated from time 0 (the system is autonomous): the enclosure's times are then exactly
  // relative to the command's start, its last step ends at or after the horizon (the wire format
  // and the plant require [0, horizon] to be covered).
  const Interval horizon = seconds_of_ns(horizon_ns);
  validator_.check(e, Segment::command(Interval(v), Interval(u), horizon), win, check_);
  if (!check_.ok) {
    ++counters_.validation_failures[static_cast<std::size_t>(level)];
    if (report.reason.empty()) {
      std::ostringstream os;
      os << "level " << static_cast<int>(level) << " (v " << v << ", u " << u << ", horizon "
         << horizon.upper() << "): " << check_.reason;
      report.reason = os.str();
    }
    return false;
  }
  TrackerCommand c;
  c.seq = next_seq_++;
  c.v = v;
  c.u = u;
  c.start_ns = t_s;
  c.horizon_ns = horizon_ns;
  c.target_box = target;
  c.level = level;
  c.enclosure = check_.steps;
  candidate_enclosure_ = check_.steps;  // for the monitor
  report.command = std::move(c);
  report.level = level;
  return true;
}

bool Tracker::try_moving(const SplinePlan& plan, const FlatState& x, const StateBox& e,
                         std::int64_t t_s, bool with_full, FallbackLevel first,
                         CycleReport& report) {
  // Reference half a period into the command: the middle of the zero-order hold.
  report.reference =
      plan.spline.at(spline_time(t_s) - plan.t0_s + 0.5 * settings_.control_period_s);
  const Control c = feedback_.control(x, *report.reference, settings_.control_period_s);
  if (with_full && try_command(e, t_s, c.v, c.u, horizon_ns_, plan.target_box, first, report)) {
    return true;
  }
  const FallbackLevel shorter =
      first == FallbackLevel::kNominal ? FallbackLevel::kShorterHorizon : first;
  for (std::int64_t h : shorter_ns_) {
    if (try_command(e, t_s, c.v, c.u, h, plan.target_box, shorter, report)) return true;
  }
  return false;
}

bool Tracker::needs_replan(const FlatState& x, std::int64_t t_s, std::size_t box) const {
  if (!spline_) return true;
  const SplinePlan& p = *spline_;
  if (box >= p.target_box || box < p.from_box) return true;
  const double s = spline_time(t_s) - p.t0_s;
  if (p.spline.duration() - s < settings_.replan_remaining_s) return true;
  const FlatReference r = p.spline.at(s);
  return std::hypot(x.z[0] - r.z[0], x.z[1] - r.z[1]) > settings_.replan_distance_m;
}

void Tracker::record(CycleReport& report) {
  const int level = static_cast<int>(report.level);
  ++counters_.commands_by_level[static_cast<std::size_t>(level)];
  if (!report.command) return;
  const TrackerCommand& c = *report.command;
  // A new command supersedes everything scheduled at or after its start (as in the plant).
  std::erase_if(sent_, [&](const Sent& s) { return s.start_ns >= c.start_ns; });
  sent_.push_back(
      {c.v, c.u, c.start_ns, c.start_ns + c.horizon_ns, std::move(candidate_enclosure_)});
}

void Tracker::forget_before(std::int64_t t) {
  // Uncertain prefix: a command may be the one in force until its own end (a later one may have
  // been refused). In process, also only until its successor starts.
  std::size_t keep = 0;
  for (std::size_t i = 0; i < sent_.size(); ++i) {
    const bool ended = sent_[i].end_ns <= t;
    const bool superseded =
        !settings_.uncertain_prefix && i + 1 < sent_.size() && sent_[i + 1].start_ns <= t;
    if (!ended && !superseded) {
      if (keep != i) sent_[keep] = std::move(sent_[i]);
      ++keep;
    }
  }
  sent_.resize(keep);
}

bool Tracker::contradicts_estimate(const StateBox& pose, std::int64_t t_p, std::string& why) {
  if (estimate_ && estimate_->time_ns <= t_p) {
    StateBox e = estimate_->box;
    build_prefix(estimate_->time_ns, t_p);
    bool ok = true;
    for (const Segment& seg : prefix_) ok = ok && validator_.enclose(e, seg, e);
    if (ok) {
      const StateBox both = intersect(e, pose);
      if (is_empty(both)) {
        std::ostringstream os;
        os.precision(17);
        os << "pose " << pose.transpose() << " at t = " << t_p
           << " ns is disjoint from the validated estimate " << e.transpose()
           << " (the state consistent with every earlier pose under the declared bounds)";
        why = os.str();
        return true;
      }
      estimate_ = Estimate{t_p, both};
      return false;
    }
    ++counters_.monitor_restarts;
  } else if (estimate_) {
    return false;  // an older pose than the estimate's: nothing to add
  }
  estimate_ = Estimate{t_p, pose};
  return false;
}

bool Tracker::contradicts_enclosure(const StateBox& pose, std::int64_t t_p) const {
  const Sent* c = in_force(t_p, false);
  if (c == nullptr) return false;
  // Times of the enclosure are relative to the command's start; only a step whose time interval
  // surely contains t_p (the outward-rounded relative time) gives a valid claim about x(t_p).
  const Interval rel = seconds_of_ns(t_p - c->start_ns);
  for (const TimedStateBox& b : c->enclosure) {
    if (rel.subset_of(b.time)) return is_empty(intersect(pose, b.box));
  }
  return false;
}

void Tracker::command_not_sent() {
  if (!sent_.empty()) sent_.pop_back();
}

void Tracker::halt_on_model_violation(const StateBox& pose, std::int64_t t_p, std::int64_t t_s,
                                      CycleReport& report) {
  ++counters_.model_violations;
  halted_ = true;
  report.reason = "the plant is outside the declared model: " + report.reason;
  StateBox e;
  // Best effort: a stop validated from the measured pose under the declared model.
  if (validate_prefix(pose, t_p, t_s, e)) {
    try_command(e, t_s, 0.0, 0.0, stop_ns_, locator_.current(), FallbackLevel::kSafeStop, report);
  }
  halt_reason_ = report.reason;
  report.status = CycleStatus::kModelViolation;
  record(report);
}

void Tracker::track_or_stop(const StateBox& e, std::int64_t start_ns, CycleReport& report) {
  const auto box = locator_.locate(tube_, e);
  if (!box) {
    ++counters_.lost;
    report.reason = "enclosure at the command start is in no tube box of the search window";
  } else {
    report.box = *box;
    const Sent* now = in_force(start_ns, true);
    const FlatState x{{e(0).mid(), e(1).mid()}, e(2).mid(), now != nullptr ? now->v : 0.0};
    if (needs_replan(x, start_ns, *box)) {
      spline_ = planner_.plan(tube_, *box, x, spline_time(start_ns));
      ++counters_.replans;
      if (!spline_->enclosure_checked) ++counters_.spline_check_failures;
    }
    report.status = CycleStatus::kTracking;
    if (try_moving(*spline_, x, e, start_ns, true, FallbackLevel::kNominal, report)) {
      return;
    }
    SplinePlan alt = planner_.plan(tube_, *box, x, spline_time(start_ns), true);
    if (try_moving(alt, x, e, start_ns, true, FallbackLevel::kOtherEndpoint, report)) {
      spline_ = alt;
      return;
    }
  }
  if (try_command(e, start_ns, 0.0, 0.0, stop_ns_, report.box, FallbackLevel::kSafeStop, report)) {
    report.status = CycleStatus::kStopped;
    spline_.reset();  // restart from rest with a fresh spline
  } else {
    report.status = box ? CycleStatus::kHolding : CycleStatus::kLost;
  }
}

CycleReport Tracker::cycle(const StateBox& pose, std::int64_t pose_ns, std::int64_t start_ns) {
  if (start_ns < pose_ns) {
    std::ostringstream os;
    os << "tracker cycle: need pose time <= start time, got " << pose_ns << " and " << start_ns
       << " ns";
    throw std::invalid_argument(os.str());
  }
  ++counters_.cycles;
  CycleReport report;
  if (arrived_ || halted_) {
    report.status = arrived_ ? CycleStatus::kFinished : CycleStatus::kHalted;
    report.reason = halt_reason_;  // the model violation that halted it, or empty
    return report;
  }
  if (!unknown_until_ns_) {
    origin_ns_ = pose_ns;
    // Rounded up to the ns: [pose, until) covers the whole unknown_command_s.
    const std::int64_t unknown = ns_floor(settings_.unknown_command_s);
    unknown_until_ns_ = pose_ns + unknown + (settings_.unknown_command_s > 0.0 ? 1 : 0);
  }
  forget_before(estimate_ ? std::min(estimate_->time_ns, pose_ns) : pose_ns);
  if (!settings_.uncertain_prefix && contradicts_enclosure(pose, pose_ns)) {
    report.reason = "pose disjoint from the validated enclosure of the command in force";
    halt_on_model_violation(pose, pose_ns, start_ns, report);
    return report;
  }
  if (contradicts_estimate(pose, pose_ns, report.reason)) {
    halt_on_model_violation(pose, pose_ns, start_ns, report);
    return report;
  }
  StateBox e;
  if (!validate_prefix(pose, pose_ns, start_ns, e)) {
    ++counters_.prefix_failures;
    report.status = CycleStatus::kPrefixInvalid;
    report.reason = "pose under the commands in force: " + check_.reason;
    record(report);
    return report;
  }
  report.predicted = e;
  report.box = locator_.current();
  if (subset_of(e, goal_) &&
      try_command(e, start_ns, 0.0, 0.0, stop_ns_, report.box, FallbackLevel::kSafeStop, report)) {
    arrived_ = true;
    report.status = CycleStatus::kArrived;
    report.level = FallbackLevel::kNominal;  // stopping at the goal is the plan, not a fallback
    record(report);
    return report;
  }
  track_or_stop(e, start_ns, report);
  record(report);
  return report;
}

std::optional<std::string> Tracker::replace_tube(Tube tube, const StateBox& goal,
                                                 const StateBox& current) {
  if (tube.boxes.empty()) return std::string("the new tube has no boxes");
  if (is_empty(goal)) return std::string("the new tube's goal is empty");
  // One full search, once per tube (not per cycle).
  TubeLocator probe(LocatorSettings{tube.boxes.size(), settings_.locator.dims});
  const auto k = probe.locate(tube, current);
  if (!k || !covered_by(current, std::span<const TubeBox>(&tube.boxes[*k], 1),
                        settings_.validator.cover)) {
    return std::string("the robot's current enclosure is not inside any box of the new tube");
  }
  tube_ = std::move(tube);
  goal_ = goal;
  locator_.reset(*k);
  spline_.reset();
  arrived_ = false;
  return std::nullopt;
}

}  // namespace vtt::tracking
