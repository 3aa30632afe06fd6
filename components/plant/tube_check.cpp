#include "plant/tube_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/interval/box.hpp"
#include "core/interval/duration.hpp"
#include "core/tracking/tube_cover.hpp"
#include "node/wire_time.hpp"

namespace vtt::plant_node {

namespace {

bool finite(const StateBox& b) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(b(i).lower()) || !std::isfinite(b(i).upper())) return false;
  }
  return true;
}

/// The core box of a wire box; empty components stay empty (Interval's constructor), so a box
/// with lower > upper or a NaN bound fails every containment check.
StateBox state_box(const msg::StateBox& b) {
  StateBox s;
  s << Interval(b.x.lower, b.x.upper), Interval(b.y.lower, b.y.upper),
      Interval(b.theta.lower, b.theta.upper);
  return s;
}

}  // namespace

std::string box_text(const StateBox& b) {
  std::ostringstream os;
  os.precision(6);
  os << "x [" << b(0).lower() << ", " << b(0).upper() << "] y [" << b(1).lower() << ", "
     << b(1).upper() << "] theta [" << b(2).lower() << ", " << b(2).upper() << "]";
  return os.str();
}

TubeCheck::TubeCheck(const TubeCheckSettings& settings)
    : settings_(settings),
      locator_(tracking::LocatorSettings{tracking::LocatorSettings{}.window_ahead,
                                         settings.validator.cover.dims}),
      validator_(settings.validator) {
  if (settings_.workspace) world_.emplace(*settings_.workspace, settings_.obstacles);
}

std::optional<std::string> TubeCheck::box_problem(std::size_t k, const StateBox& b) const {
  const std::string where = "box " + std::to_string(k) + " " + box_text(b);
  if (is_empty(b) || !finite(b)) return where + " is empty or not finite";
  if (world_ && !world_->is_valid(b)) {
    return where + " leaves the workspace or meets an obstacle of the plant's scenario";
  }
  return std::nullopt;
}

PreparedTube TubeCheck::prepare(const msg::Tube& m) const {
  PreparedTube out;
  out.plan_id = m.plan_id;
  if (!settings_.frame_id.empty() && m.header.frame_id != settings_.frame_id) {
    out.problem =
        "frame \"" + m.header.frame_id + "\" is not the plant's \"" + settings_.frame_id + "\"";
    return out;
  }
  if (m.boxes.empty()) {
    out.problem = "it has no boxes";
    return out;
  }
  Tube t;
  t.plan_id = m.plan_id;
  t.boxes.reserve(m.boxes.size());
  for (std::size_t k = 0; k < m.boxes.size(); ++k) {
    const msg::TubeBox& b = m.boxes[k];
    TubeBox box;
    box.time = Interval(b.time.lower, b.time.upper);
    box.state = state_box(b.state);
    auto problem = box_problem(k, box.state);
    if (!problem && box.time.is_empty()) problem = "box " + std::to_string(k) + ": empty time";
    if (problem) {
      out.problem = std::move(*problem);
      return out;
    }
    t.boxes.push_back(box);
  }
  // Tube.msg: the tube leads from its start box to the goal (a rogue tail of the real tube,
  // containing the robot, would still be none).
  const StateBox initial = state_box(m.initial);
  if (!subset_of(initial, t.boxes.front().state)) {
    out.problem = "box 0 " + box_text(t.boxes.front().state) + " does not contain the start " +
                  box_text(initial);
    return out;
  }
  out.tube = std::move(t);
  out.goal = state_box(m.goal);
  return out;
}

std::string TubeCheck::install(PreparedTube p, const std::optional<StateBox>& own_pose) {
  const std::string id = std::to_string(p.plan_id);
  const std::string keeping = " (keeping plan " + std::to_string(plan_id()) + "): ";
  if (p.tube && tube_ && p.plan_id == tube_->plan_id) return "tube " + id + " again: kept";
  std::optional<std::size_t> k;
  if (p.tube && own_pose) {
    // Once per tube: where along it the robot is (a search of the whole tube).
    tracking::TubeLocator probe({p.tube->boxes.size(), settings_.validator.cover.dims});
    k = probe.locate(*p.tube, *own_pose);
    if (!k || !tracking::covered_by(*own_pose, std::span(&p.tube->boxes[*k], 1),
                                    settings_.validator.cover)) {
      p.problem = "the plant's own pose " + box_text(*own_pose) + " is in none of its boxes";
      p.tube.reset();
    }
  }
  if (!p.tube) {
    ++tubes_refused_;
    return "refused tube " + id + keeping + p.problem;
  }
  const std::string replaced = tube_ ? " (replaces plan " + std::to_string(plan_id()) + ")" : "";
  tube_ = std::move(p.tube);
  locator_.reset(k.value_or(0));
  relocate_ = !k;  // without a pose yet: search the whole tube at the first command
  return "tube " + id + ": " + std::to_string(tube_->boxes.size()) + " boxes" + replaced;
}

std::string TubeCheck::on_malformed_tube(const std::string& reason) {
  ++tubes_refused_;
  return "refused tube (keeping plan " + std::to_string(plan_id()) + "): " + reason;
}

TubeProblem TubeCheck::locate(const StateBox& pose) {
  std::optional<std::size_t> k;
  if (relocate_) {
    // Once per tube: where along the new tube the robot is (a full search).
    tracking::TubeLocator probe({tube_->boxes.size(), settings_.validator.cover.dims});
    k = probe.locate(*tube_, pose);
    if (k) {
      locator_.reset(*k);
      relocate_ = false;
    }
  } else {
    k = locator_.locate(*tube_, pose);
  }
  if (!k) {
    window_ = {};
    return "the plant's own pose " + box_text(pose) + " is in no box of tube " +
           std::to_string(tube_->plan_id) + " near box " + std::to_string(locator_.current());
  }
  const std::size_t last = tube_->boxes.size() - 1;
  const std::size_t lo = *k > settings_.behind_boxes ? *k - settings_.behind_boxes : 0;
  const std::size_t hi = std::min(*k + settings_.ahead_boxes, last);
  window_ = std::span<const TubeBox>(tube_->boxes.data() + lo, hi - lo + 1);
  return std::nullopt;
}

std::string TubeCheck::window_text() const {
  const auto lo = static_cast<std::size_t>(window_.data() - tube_->boxes.data());
  return "tube boxes " + std::to_string(lo) + ".." + std::to_string(lo + window_.size() - 1) +
         " of plan " + std::to_string(tube_->plan_id);
}

TubeProblem TubeCheck::check_claim(const msg::Command& c) const {
  if (c.enclosure.empty()) return std::string("the command claims no enclosure");
  for (std::size_t i = 0; i < c.enclosure.size(); ++i) {
    const msg::TimedStateBox& step = c.enclosure[i];
    const StateBox b = state_box(step.box);
    if (!tracking::covered_by(b, window_, settings_.validator.cover)) {
      std::ostringstream os;
      os.precision(6);
      os << "claimed enclosure step " << i << " [" << step.time.lower << ", " << step.time.upper
         << "] s: " << box_text(b) << " is not inside " << window_text();
      return os.str();
    }
  }
  return std::nullopt;
}

TubeProblem TubeCheck::revalidate(const msg::Command& c, const OwnMotion& own) {
  const auto begin = std::chrono::steady_clock::now();
  TubeProblem problem = simulate(c, own);
  const std::int64_t took =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - begin)
          .count();
  ++cost_.count;
  cost_.total_ns += took;
  cost_.max_ns = std::max(cost_.max_ns, took);
  return problem;
}

bool TubeCheck::piece(StateBox& box, const tracking::Segment& s, const char* what,
                      std::string& problem) {
  // Each piece is integrated from time 0: the system is autonomous, and the command's own piece
  // then runs on exactly the tracker's step grid (its enclosure times are relative to start).
  validator_.check(box, s, window_, scratch_);
  if (scratch_.ok) {
    box = scratch_.end;
    return true;
  }
  std::ostringstream os;
  os.precision(6);
  os << what << " (v " << s.v.lower() << " m/s, u " << s.u.lower() << " rad/s"
     << (s.braked ? ", braked" : "") << ", " << s.duration.upper() << " s) from " << box_text(box)
     << ": " << scratch_.reason;
  if (!scratch_.steps.empty()) {
    os << " (" << box_text(scratch_.steps.back().box) << " not inside " << window_text() << ")";
  }
  problem = os.str();
  return false;
}

TubeProblem TubeCheck::simulate(const msg::Command& c, const OwnMotion& own) {
  const std::int64_t start = node::to_ns(c.start);
  StateBox box = *own.pose;
  std::string problem;
  auto braked = [](std::int64_t ns) { return tracking::Segment::brake(seconds_of_ns(ns)); };
  // From the pose to the command's start under what the plant has scheduled: each control is in
  // force from its start until its end or the next one's start; braked in the gaps. Controls
  // starting at or after the command's start are superseded by it.
  std::int64_t t = own.pose_ns;
  const std::span<const ScheduledControl> s = own.schedule;
  for (std::size_t i = 0; i < s.size() && s[i].start_ns < start; ++i) {
    const std::int64_t next = i + 1 < s.size() ? std::min(s[i + 1].start_ns, start) : start;
    const std::int64_t from = std::max(s[i].start_ns, t);
    const std::int64_t to = std::min(s[i].end_ns, next);
    if (from >= to) continue;  // over before t, or superseded before it began
    if (from > t && !piece(box, braked(from - t), "braked before a scheduled command", problem)) {
      return problem;
    }
    const auto seg =
        tracking::Segment::command(Interval(s[i].v), Interval(s[i].u), seconds_of_ns(to - from));
    if (!piece(box, seg, "a scheduled command", problem)) return problem;
    t = to;
  }
  if (t < start && !piece(box, braked(start - t), "braked until the start", problem)) {
    return problem;
  }
  const auto command = tracking::Segment::command(Interval(c.v), Interval(c.u),
                                                  seconds_of_ns(node::to_ns(c.horizon)));
  if (!piece(box, command, "the command", problem)) return problem;
  return std::nullopt;
}

}  // namespace vtt::plant_node
