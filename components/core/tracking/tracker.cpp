#include "core/tracking/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vtt::tracking {

namespace {

// Commands remembered: enough that every command whose window can still be open is known
// (horizon / period + 2 with the defaults: 0.1 s / 0.02 s + 2 = 7).
constexpr std::size_t kSentHistory = 8;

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
      validator_(settings_.validator) {}

const Tracker::Sent* Tracker::in_force(double t, bool left_limit) const {
  // The latest command started at t (strictly before t for the left limit) and not yet expired.
  for (auto it = sent_.rbegin(); it != sent_.rend(); ++it) {
    const bool started = left_limit ? it->start_s < t : it->start_s <= t;
    if (!started) continue;
    const bool alive =
        left_limit ? t <= it->start_s + it->horizon_s : t < it->start_s + it->horizon_s;
    return alive ? &*it : nullptr;
  }
  return nullptr;
}

void Tracker::build_prefix(double t_p, double t_s) {
  prefix_.clear();
  if (settings_.uncertain_prefix) {
    // Any command whose window meets [t_p, t_s] may be the one applied (a later one may have been
    // refused by the plant), or none (braked): one segment with the hull of their controls and 0.
    Interval v(0.0), u(0.0);
    for (const Sent& c : sent_) {
      if (c.start_s < t_s && c.start_s + c.horizon_s > t_p) {
        v = hull(v, Interval(c.v));
        u = hull(u, Interval(c.u));
      }
    }
    const bool braked = v == Interval(0.0) && u == Interval(0.0);
    if (t_s > t_p) prefix_.push_back(Segment{v, u, t_s - t_p, braked});
    return;
  }
  // Cut [t_p, t_s] at every start and expiry of the commands sent; on each piece one command (or
  // none: braked) is in force.
  std::array<double, 2 * kSentHistory + 2> cuts{};
  std::size_t n = 0;
  cuts[n++] = t_p;
  for (const Sent& s : sent_) {
    for (double e : {s.start_s, s.start_s + s.horizon_s}) {
      if (e > t_p && e < t_s) cuts[n++] = e;
    }
  }
  cuts[n++] = t_s;
  std::sort(cuts.begin(), cuts.begin() + static_cast<std::ptrdiff_t>(n));
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double a = cuts[k], b = cuts[k + 1];
    if (!(b > a)) continue;
    const Sent* c = in_force(a, false);
    prefix_.push_back(c != nullptr ? Segment{Interval(c->v), Interval(c->u), b - a, false}
                                   : Segment{Interval(0.0), Interval(0.0), b - a, true});
  }
}

std::span<const TubeBox> Tracker::window(std::size_t lo_box, std::size_t hi_box) const {
  const std::size_t last = tube_.boxes.size() - 1;
  const std::size_t lo = lo_box > settings_.check_behind ? lo_box - settings_.check_behind : 0;
  const std::size_t hi = std::min(hi_box + settings_.check_ahead, last);
  return {tube_.boxes.data() + lo, hi - lo + 1};
}

bool Tracker::validate_prefix(const StateBox& pose, double t_p, double t_s, StateBox& at_start) {
  build_prefix(t_p, t_s);
  const std::size_t here = locator_.current();
  const auto win = window(here, here + settings_.locator.window_ahead);
  at_start = pose;
  double t = t_p;
  for (const Segment& seg : prefix_) {
    validator_.check(at_start, t, seg, win, check_);
    if (!check_.ok) return false;
    at_start = check_.end;
    t += seg.duration_s;
  }
  // Without a prefix (t_s == t_p) the pose itself must be in the tube.
  if (prefix_.empty()) return covered_by(pose, win, settings_.validator.cover);
  return true;
}

bool Tracker::try_command(const StateBox& e, double t_s, double v, double u, double horizon,
                          std::size_t target, FallbackLevel level, CycleReport& report) {
  const auto win = window(std::min(report.box, target), std::max(report.box, target));
  // Validated from time 0 (the system is autonomous): the enclosure's times are then exactly
  // relative to the command's start, its last step ends exactly at the horizon (the wire format
  // and the plant require [0, horizon] to be covered).
  validator_.check(e, 0.0, Segment{Interval(v), Interval(u), horizon, false}, win, check_);
  if (!check_.ok) {
    ++counters_.validation_failures[static_cast<std::size_t>(level)];
    if (report.reason.empty()) {
      std::ostringstream os;
      os << "level " << static_cast<int>(level) << " (v " << v << ", u " << u << ", horizon "
         << horizon << "): " << check_.reason;
      report.reason = os.str();
    }
    return false;
  }
  TrackerCommand c;
  c.seq = next_seq_++;
  c.v = v;
  c.u = u;
  c.start_s = t_s;
  c.horizon_s = horizon;
  c.target_box = target;
  c.level = level;
  c.enclosure = check_.steps;
  candidate_enclosure_ = check_.steps;  // for the monitor
  report.command = std::move(c);
  report.level = level;
  return true;
}

bool Tracker::try_moving(const SplinePlan& plan, const FlatState& x, const StateBox& e, double t_s,
                         bool with_full, FallbackLevel first, CycleReport& report) {
  // Reference half a period into the command: the middle of the zero-order hold.
  report.reference = plan.spline.at(t_s - plan.t0_s + 0.5 * settings_.control_period_s);
  const Control c = feedback_.control(x, *report.reference, settings_.control_period_s);
  if (with_full &&
      try_command(e, t_s, c.v, c.u, settings_.horizon_s, plan.target_box, first, report)) {
    return true;
  }
  const FallbackLevel shorter =
      first == FallbackLevel::kNominal ? FallbackLevel::kShorterHorizon : first;
  for (double h : settings_.shorter_horizons_s) {
    if (try_command(e, t_s, c.v, c.u, h, plan.target_box, shorter, report)) return true;
  }
  return false;
}

bool Tracker::needs_replan(const FlatState& x, double t_s, std::size_t box) const {
  if (!spline_) return true;
  const SplinePlan& p = *spline_;
  if (box >= p.target_box || box < p.from_box) return true;
  const double s = t_s - p.t0_s;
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
  std::erase_if(sent_, [&](const Sent& s) { return s.start_s >= c.start_s; });
  sent_.push_back({c.v, c.u, c.start_s, c.horizon_s, std::move(candidate_enclosure_)});
  if (sent_.size() > kSentHistory) sent_.erase(sent_.begin());
}

bool Tracker::contradicts_enclosure(const StateBox& pose, double t_p) const {
  const Sent* c = in_force(t_p, false);
  if (c == nullptr) return false;
  // Times of the enclosure are relative to the command's start; only a step whose time interval
  // surely contains t_p (the outward-rounded relative time) gives a valid claim about x(t_p).
  const Interval rel = Interval(t_p) - Interval(c->start_s);
  for (const TimedStateBox& b : c->enclosure) {
    if (rel.subset_of(b.time)) return is_empty(intersect(pose, b.box));
  }
  return false;
}

void Tracker::command_not_sent() {
  if (!sent_.empty()) sent_.pop_back();
}

void Tracker::halt_on_model_violation(const StateBox& pose, double t_p, double t_s,
                                      CycleReport& report) {
  ++counters_.model_violations;
  halted_ = true;
  report.reason = "pose disjoint from the validated enclosure: the plant is outside the model";
  StateBox e;
  // Best effort: a stop validated from the measured pose under the declared model.
  if (validate_prefix(pose, t_p, t_s, e)) {
    try_command(e, t_s, 0.0, 0.0, settings_.stop_horizon_s, locator_.current(),
                FallbackLevel::kSafeStop, report);
  }
  report.status = CycleStatus::kModelViolation;
  record(report);
}

void Tracker::track_or_stop(const StateBox& e, double start_s, CycleReport& report) {
  const auto box = locator_.locate(tube_, e);
  if (!box) {
    ++counters_.lost;
    report.reason = "enclosure at the command start is in no tube box of the search window";
  } else {
    report.box = *box;
    const Sent* now = in_force(start_s, true);
    const FlatState x{{e(0).mid(), e(1).mid()}, e(2).mid(), now != nullptr ? now->v : 0.0};
    if (needs_replan(x, start_s, *box)) {
      spline_ = planner_.plan(tube_, *box, x, start_s);
      ++counters_.replans;
      if (!spline_->enclosure_checked) ++counters_.spline_check_failures;
    }
    report.status = CycleStatus::kTracking;
    if (try_moving(*spline_, x, e, start_s, true, FallbackLevel::kNominal, report)) {
      return;
    }
    SplinePlan alt = planner_.plan(tube_, *box, x, start_s, true);
    if (try_moving(alt, x, e, start_s, true, FallbackLevel::kOtherEndpoint, report)) {
      spline_ = alt;
      return;
    }
  }
  if (try_command(e, start_s, 0.0, 0.0, settings_.stop_horizon_s, report.box,
                  FallbackLevel::kSafeStop, report)) {
    report.status = CycleStatus::kStopped;
    spline_.reset();  // restart from rest with a fresh spline
  } else {
    report.status = box ? CycleStatus::kHolding : CycleStatus::kLost;
  }
}

CycleReport Tracker::cycle(const StateBox& pose, double pose_time_s, double start_s) {
  if (!std::isfinite(pose_time_s) || !std::isfinite(start_s) || start_s < pose_time_s) {
    std::ostringstream os;
    os << "tracker cycle: need finite pose time <= start time, got " << pose_time_s << " and "
       << start_s;
    throw std::invalid_argument(os.str());
  }
  ++counters_.cycles;
  CycleReport report;
  if (arrived_ || halted_) {
    report.status = arrived_ ? CycleStatus::kFinished : CycleStatus::kHalted;
    return report;
  }
  if (!settings_.uncertain_prefix && contradicts_enclosure(pose, pose_time_s)) {
    halt_on_model_violation(pose, pose_time_s, start_s, report);
    return report;
  }
  StateBox e;
  if (!validate_prefix(pose, pose_time_s, start_s, e)) {
    ++counters_.prefix_failures;
    report.status = CycleStatus::kPrefixInvalid;
    report.reason = "pose under the commands in force: " + check_.reason;
    record(report);
    return report;
  }
  report.predicted = e;
  report.box = locator_.current();
  if (subset_of(e, goal_) && try_command(e, start_s, 0.0, 0.0, settings_.stop_horizon_s, report.box,
                                         FallbackLevel::kSafeStop, report)) {
    arrived_ = true;
    report.status = CycleStatus::kArrived;
    report.level = FallbackLevel::kNominal;  // stopping at the goal is the plan, not a fallback
    record(report);
    return report;
  }
  track_or_stop(e, start_s, report);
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
