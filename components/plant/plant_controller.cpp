#include "plant/plant_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/interval/box.hpp"
#include "node/wire_time.hpp"

namespace vtt::plant_node {

namespace {

constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();
/// The brake on silence drops every command in force or scheduled (DubinsPlant::brake) and is
/// recorded for the re-check as a stop window of 1 ns that supersedes them: braked during it and
/// after it, the car holds its pose exactly (core/model/stop_model.hpp).
constexpr std::int64_t kBrakeNs = 1;

/// What the simulated car applies: the declared bounds times applied_disturbance_scale.
ActuationDisturbance applied_bounds(const ControllerSettings& s) {
  const double k = s.applied_disturbance_scale;
  if (!(k >= 0.0) || !std::isfinite(k)) {
    std::ostringstream os;
    os << "PlantController: applied_disturbance_scale must be finite and >= 0, got " << k;
    throw std::invalid_argument(os.str());
  }
  return {s.disturbance.dv * k, s.disturbance.du * k};
}

}  // namespace

std::uint64_t PlantCounters::refused_total() const {
  std::uint64_t n = 0;
  for (const std::uint64_t r : refused) n += r;
  return n;
}

PlantController::PlantController(const ControllerSettings& settings, std::int64_t epoch_ns)
    : settings_(settings),
      epoch_ns_(epoch_ns),
      time_ns_(epoch_ns),
      plant_(settings.x0,
             plant::DisturbanceSource(applied_bounds(settings), settings.disturbance_mode,
                                      settings.seed * 2 + 1, settings.switch_period_s),
             0.0),
      sensor_(settings.sensor, settings.seed * 2 + 2, settings.sensor_mode),
      gate_(settings.gate) {
  if (is_empty(settings.goal)) throw std::invalid_argument("PlantController: empty goal box");
  if (settings.disturbance_mode == plant::DisturbanceMode::kAdversarial) {
    throw std::invalid_argument(
        "PlantController: adversarial disturbance needs an adversary before the first tube; "
        "use worst_case");
  }
  const ActuationDisturbance& applied = plant_.disturbance().bounds();
  if (applied.dv > settings.disturbance.dv || applied.du > settings.disturbance.du) {
    std::ostringstream os;
    os << "simulating beyond the declared bounds: the car applies |d| <= " << applied.dv
       << ", |e| <= " << applied.du << " rad/s (applied_disturbance_scale "
       << settings.applied_disturbance_scale
       << "), the scenario declares |d| <= " << settings.disturbance.dv
       << ", |e| <= " << settings.disturbance.du << " rad/s: the proof does not cover this run";
    event(true, os.str());
  }
}

std::vector<PlantEvent> PlantController::take_events() { return std::exchange(events_, {}); }

void PlantController::event(bool warning, const std::string& text) {
  std::ostringstream os;
  os.precision(3);
  os << std::fixed << "t=" << rel(time_ns_) << " s: " << text;
  events_.push_back({warning, os.str()});
}

bool PlantController::commanded_at(std::int64_t t) const {
  for (auto w = windows_.rbegin(); w != windows_.rend(); ++w) {
    if (w->start_ns <= t) return t < w->end_ns;
  }
  return false;
}

bool PlantController::expecting_at(std::int64_t t) const {
  // A window is in force from its start until its end or the next window's start.
  for (std::size_t i = 0; i < windows_.size(); ++i) {
    const std::int64_t end = i + 1 < windows_.size()
                                 ? std::min(windows_[i].end_ns, windows_[i + 1].start_ns)
                                 : windows_[i].end_ns;
    if (!is_stop(windows_[i]) && end > t) return true;
  }
  return false;
}

std::int64_t PlantController::next_change_after(std::int64_t t) const {
  std::int64_t next = kNever;
  for (const Window& w : windows_) {
    if (w.start_ns > t) next = std::min(next, w.start_ns);
    if (w.start_ns <= t && w.end_ns > t) next = std::min(next, w.end_ns);
  }
  return next;
}

void PlantController::advance(std::int64_t now_ns) {
  while (time_ns_ < now_ns) {
    step_to(std::min(now_ns, next_change_after(time_ns_)));
  }
  drop_stale_awaiting();
}

void PlantController::step_to(std::int64_t t) {
  plant_.advance_to(rel(t));
  time_ns_ = t;
  note_motion(t);
  // Rule (b) re-validates from the latest pose: keep every window that may be in force since.
  prune(pose_ ? std::min(t, pose_ns_) : t);
}

void PlantController::note_motion(std::int64_t t) {
  const Window* in_force = nullptr;
  for (auto w = windows_.rbegin(); w != windows_.rend(); ++w) {
    if (w->start_ns <= t) {
      if (t < w->end_ns) in_force = &*w;
      break;
    }
  }
  const bool moving = in_force != nullptr && !is_stop(*in_force);
  if (moving && !was_moving_) {
    if (was_stopped_by_fault_) {
      ++counters_.resumes;
      event(false, "resumed: a valid command is in force again");
    } else if (!ever_moved_) {
      event(false, "moving: first command in force");
    }
    ever_moved_ = true;
    was_stopped_by_fault_ = false;
    silence_brake_ = false;
    state_text_ = "moving";
  } else if (!moving && was_moving_ && !silence_brake_) {
    if (in_force != nullptr) {
      state_text_ = "stopped by the tracker's stop command";
      event(false, state_text_);
    } else {
      ++counters_.safe_stops;
      was_stopped_by_fault_ = true;
      state_text_ = "stopped: the command expired with no successor (v = 0)";
      event(true, "safe stop: " + state_text_.substr(9));
    }
  }
  was_moving_ = moving;
}

void PlantController::prune(std::int64_t t) {
  // A window whose successor has started is never in force again; nor is an expired one.
  while (windows_.size() >= 2 && windows_[1].start_ns <= t) windows_.erase(windows_.begin());
  if (!windows_.empty() && windows_.front().end_ns <= t) windows_.erase(windows_.begin());
}

void PlantController::schedule(const Window& w) {
  std::erase_if(windows_, [&](const Window& s) { return s.start_ns >= w.start_ns; });
  windows_.push_back(w);
}

Verdict PlantController::on_command(const msg::Command& c, std::int64_t now_ns) {
  advance(now_ns);
  ++counters_.received;
  Verdict verdict = goal_reached_ ? Verdict{Refusal::kFinished, "the goal is already reached"}
                                  : gate_.judge(c, time_ns_, {pose_, pose_ns_, windows_});
  if (verdict.refusal == Refusal::kNoTube) {
    // The tracker commands only once it has the tube, but the tube may reach the plant a few ms
    // after the first command (another reader, another vendor): hold the newest such command
    // until the tube arrives, and judge it then by every rule, or refuse it at its start.
    if (awaiting_tube_) refuse(*awaiting_tube_, verdict);
    awaiting_tube_ = c;
    return verdict;
  }
  return apply(c, verdict);
}

Verdict PlantController::apply(const msg::Command& c, Verdict verdict) {
  if (verdict.accepted()) {
    const std::int64_t start = node::to_ns(c.start);
    const std::int64_t horizon = node::to_ns(c.horizon);
    if (!plant_.submit({c.v, c.u, rel(start), static_cast<double>(horizon) * 1e-9})) {
      verdict = {Refusal::kLate, "the simulation refused it (start before its time)"};
    } else {
      gate_.accept(c);
      schedule({start, start + horizon, c.v, c.u});
      ++counters_.accepted;
      note_motion(time_ns_);
      return verdict;
    }
  }
  refuse(c, verdict);
  return verdict;
}

void PlantController::refuse(const msg::Command& c, const Verdict& verdict) {
  ++counters_.refused[static_cast<std::size_t>(*verdict.refusal)];
  last_refusal_ = "seq " + std::to_string(c.seq) + ": " + std::string(to_string(*verdict.refusal)) +
                  ": " + verdict.detail;
  event(true, "refused command " + last_refusal_);
}

void PlantController::drop_stale_awaiting() {
  if (awaiting_tube_ && node::to_ns(awaiting_tube_->start) < time_ns_) {
    refuse(*awaiting_tube_, {Refusal::kNoTube, "no tube received before its start"});
    awaiting_tube_.reset();
  }
}

void PlantController::on_tube(PreparedTube tube, std::int64_t now_ns) {
  advance(now_ns);
  const std::uint64_t refused = gate_.tube().tubes_refused();
  // The worst-case disturbance pushes away from the centre of the tube in force: built from a
  // new plan here (install takes the tube), installed only if the plant adopts that plan.
  const std::uint64_t plan = tube.plan_id;
  plant::DisturbanceSource::Adversary adversary;
  if (tube.tube && !tube.tube->boxes.empty() && plan != gate_.tube().plan_id()) {
    std::vector<StateBox> boxes;
    boxes.reserve(tube.tube->boxes.size());
    for (const TubeBox& b : tube.tube->boxes) boxes.push_back(b.state);
    const bool pose = settings_.gate.tube.validator.cover.dims == tracking::CoverDims::kPose;
    adversary = plant::away_from_tube_centre(std::move(boxes), pose ? 3 : 2);
  }
  const bool had_plan = gate_.tube().has_tube();
  const std::uint64_t previous_plan = had_plan ? gate_.tube().plan_id() : 0;
  const StateBox goal = tube.goal;
  const std::string line = gate_.install_tube(std::move(tube), pose_);
  event(gate_.tube().tubes_refused() > refused, line);
  const bool adopted = gate_.tube().has_tube() && gate_.tube().plan_id() == plan &&
                       (!had_plan || previous_plan != plan);
  if (adopted && settings_.goal_from_tube && !is_empty(goal)) {
    settings_.goal = goal;
    if (goal_reached_) {
      goal_reached_ = false;
      state_text_ = "waiting for commands";
      event(false, "new goal " + box_text(goal) + " from tube " + std::to_string(plan));
    }
  }
  if (adversary && gate_.tube().has_tube() && gate_.tube().plan_id() == plan) {
    plant_.disturbance().set_adversary(std::move(adversary));
  }
  if (awaiting_tube_ && gate_.tube().has_tube()) {
    const msg::Command c = *std::exchange(awaiting_tube_, std::nullopt);
    apply(c, gate_.judge(c, time_ns_, {pose_, pose_ns_, windows_}));
  }
}

void PlantController::on_malformed_tube(const std::string& reason) {
  event(true, gate_.refuse_tube(reason));
}

void PlantController::on_malformed_command(const std::string& reason) {
  // validate() words a NaN or infinite number as "... is not a finite number" or "NaN bound".
  const bool non_finite = reason.find("not a finite number") != std::string::npos ||
                          reason.find("NaN") != std::string::npos;
  const Refusal r = non_finite ? Refusal::kNonFinite : Refusal::kMalformed;
  ++counters_.received;
  ++counters_.refused[static_cast<std::size_t>(r)];
  last_refusal_ = std::string(to_string(r)) + ": " + reason;
  event(true, "refused command " + last_refusal_);
}

void PlantController::on_silence(Silence cause, std::int64_t now_ns) {
  advance(now_ns);
  if (goal_reached_ || !expecting_at(time_ns_)) {
    ++counters_.idle_silences;
    return;
  }
  const char* why = cause == Silence::kDeadlineMissed ? "command deadline missed"
                                                      : "the tracker's command writer is gone";
  ++(cause == Silence::kDeadlineMissed ? counters_.deadline_misses : counters_.tracker_lost);
  ++counters_.safe_stops;
  std::int64_t cancelled_end = time_ns_;
  for (const Window& w : windows_) cancelled_end = std::max(cancelled_end, w.end_ns);
  gate_.cancel_until(cancelled_end);
  plant_.brake();
  schedule({time_ns_, time_ns_ + kBrakeNs, 0.0, 0.0});
  silence_brake_ = true;
  was_stopped_by_fault_ = true;
  was_moving_ = false;
  state_text_ = std::string("stopped: ") + why + " (v = 0)";
  std::ostringstream os;
  os.precision(3);
  os << std::fixed << "safe stop at once: " << why
     << "; commands starting before t=" << rel(cancelled_end) << " s are refused";
  event(true, os.str());
}

StateBox PlantController::measure() {
  ++counters_.poses;
  StateBox enclosure = sensor_.measure(plant_.true_state());
  pose_ = enclosure;
  pose_ns_ = time_ns_;
  const bool idle = !commanded_at(time_ns_) && next_change_after(time_ns_) == kNever;
  if (!goal_reached_ && idle && subset_of(enclosure, settings_.goal)) {
    goal_reached_ = true;
    goal_time_ns_ = time_ns_;
    state_text_ = "goal reached";
    event(false, "goal reached: pose enclosure " + box_text(enclosure) + " inside the goal " +
                     box_text(settings_.goal));
  }
  return enclosure;
}

}  // namespace vtt::plant_node
