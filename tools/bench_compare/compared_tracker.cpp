#include "bench_compare/compared_tracker.hpp"

#include <cmath>
#include <stdexcept>

#include "core/interval/duration.hpp"
#include "core/model/dubins_car.hpp"

namespace vtt::bench_compare {

namespace {

/// The pose box's centre carried from pose_ns to start_ns under the command last sent (braked
/// where none is in force), and the box moved by the same displacement (the nominal prediction
/// of an unvalidated tracker: no disturbance, no enclosure).
StateBox predicted(const StateBox& pose, std::int64_t pose_ns, std::int64_t start_ns,
                   const std::optional<Decision::Command>& last) {
  if (!last || start_ns <= pose_ns) return pose;
  const std::int64_t from = std::max(pose_ns, last->start_ns);
  const std::int64_t to = std::min(start_ns, last->start_ns + last->horizon_ns);
  if (to <= from) return pose;
  const Eigen::Vector3d c(pose(0).mid(), pose(1).mid(), pose(2).mid());
  const Eigen::Vector3d x = DubinsCar::flow<double>(c, last->v, last->u, approx_seconds(to - from));
  StateBox out = pose;
  for (int i = 0; i < 3; ++i) out(i) = pose(i) + Interval(x[i] - c[i]);
  return out;
}

bool in_goal_xy(const StateBox& box, const StateBox& goal) {
  return box(0).subset_of(goal(0)) && box(1).subset_of(goal(1));
}

Decision::Command stop_at(std::int64_t start_ns, std::int64_t horizon_ns) {
  return {0.0, 0.0, start_ns, horizon_ns};
}

}  // namespace

std::vector<Eigen::Vector2d> box_centres(const Tube& tube) {
  std::vector<Eigen::Vector2d> pts;
  for (const TubeBox& b : tube.boxes) {
    const Eigen::Vector2d c(b.state(0).mid(), b.state(1).mid());
    if (pts.empty() || (c - pts.back()).norm() > 1e-9) pts.push_back(c);
  }
  return pts;
}

ValidatedTracker::ValidatedTracker(const tracking::TrackerSettings& settings, const Tube& tube,
                                   const StateBox& goal)
    : tracker_(settings, tube, goal) {}

Decision ValidatedTracker::cycle(const StateBox& pose, std::int64_t pose_ns,
                                 std::int64_t start_ns) {
  const tracking::CycleReport rep = tracker_.cycle(pose, pose_ns, start_ns);
  Decision d;
  if (rep.command)
    d.command = {rep.command->v, rep.command->u, rep.command->start_ns, rep.command->horizon_ns};
  using tracking::CycleStatus;
  d.arrived = rep.status == CycleStatus::kArrived;
  d.safe_stop = rep.status == CycleStatus::kStopped;
  d.halted = rep.status == CycleStatus::kModelViolation || rep.status == CycleStatus::kHalted;
  return d;
}

NominalFlatTracker::NominalFlatTracker(const tracking::TrackerSettings& settings, Tube tube,
                                       const StateBox& goal)
    : settings_(settings),
      tube_(std::move(tube)),
      goal_(goal),
      feedback_(settings.feedback),
      planner_(settings.reference, settings.feedback),
      locator_(settings.locator) {
  if (tube_.boxes.empty()) throw std::invalid_argument("nominal tracker: the tube has no boxes");
}

bool NominalFlatTracker::needs_replan(const tracking::FlatState& x, double t_s,
                                      std::size_t box) const {
  // The validated tracker's rules (tracker.hpp, step 4) with the same settings.
  if (!spline_) return true;
  const tracking::SplinePlan& p = *spline_;
  if (box >= p.target_box || box < p.from_box) return true;
  const double s = t_s - p.t0_s;
  if (p.spline.duration() - s < settings_.replan_remaining_s) return true;
  const tracking::FlatReference r = p.spline.at(s);
  return std::hypot(x.z[0] - r.z[0], x.z[1] - r.z[1]) > settings_.replan_distance_m;
}

Decision NominalFlatTracker::cycle(const StateBox& pose, std::int64_t pose_ns,
                                   std::int64_t start_ns) {
  Decision d;
  if (arrived_) return d;
  if (origin_ns_ < 0) origin_ns_ = pose_ns;
  const StateBox e = predicted(pose, pose_ns, start_ns, last_);
  const std::int64_t horizon_ns = ns_floor(settings_.horizon_s);
  if (in_goal_xy(e, goal_)) {
    arrived_ = true;
    d.arrived = true;
    d.command = stop_at(start_ns, ns_floor(settings_.stop_horizon_s));
    return d;
  }
  // Lost (no box holds the pose or its centre): keep following from the last box found.
  const std::size_t box = locator_.locate(tube_, e).value_or(locator_.current());
  const bool running = last_ && start_ns < last_->start_ns + last_->horizon_ns;
  const tracking::FlatState x{{e(0).mid(), e(1).mid()}, e(2).mid(), running ? last_->v : 0.0};
  const double t_s = approx_seconds(start_ns - origin_ns_);
  if (needs_replan(x, t_s, box)) spline_ = planner_.plan(tube_, box, x, t_s);
  const tracking::FlatReference r =
      spline_->spline.at(t_s - spline_->t0_s + 0.5 * settings_.control_period_s);
  const tracking::Control c = feedback_.control(x, r, settings_.control_period_s);
  d.command = Decision::Command{c.v, c.u, start_ns, horizon_ns};
  last_ = d.command;
  return d;
}

PurePursuitTracker::PurePursuitTracker(const PurePursuitSettings& settings, const Tube& tube,
                                       const StateBox& goal, double horizon_s)
    : settings_(settings), path_(box_centres(tube)), goal_(goal), horizon_ns_(ns_floor(horizon_s)) {
  check_pure_pursuit_settings(settings_);
}

Decision PurePursuitTracker::cycle(const StateBox& pose, std::int64_t pose_ns,
                                   std::int64_t start_ns) {
  Decision d;
  if (arrived_) return d;
  const StateBox e = predicted(pose, pose_ns, start_ns, last_);
  if (in_goal_xy(e, goal_)) {
    arrived_ = true;
    d.arrived = true;
    d.command = stop_at(start_ns, horizon_ns_);
    return d;
  }
  const Eigen::Vector3d p(e(0).mid(), e(1).mid(), e(2).mid());
  const Eigen::Vector2d target = path_.lookahead_point(p.head<2>(), settings_.lookahead_m);
  const double kappa = pursuit_curvature(p, target);
  const tracking::Control c =
      limited_command(settings_, regulated_speed(settings_, kappa, path_.remaining_m()), kappa);
  d.command = Decision::Command{c.v, c.u, start_ns, horizon_ns_};
  last_ = d.command;
  return d;
}

}  // namespace vtt::bench_compare
