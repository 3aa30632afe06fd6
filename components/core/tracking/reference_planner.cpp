#include "core/tracking/reference_planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/tracking/tube_cover.hpp"

namespace vtt::tracking {

namespace {

std::array<double, 2> planar_mid(const TubeBox& b) { return {b.state(0).mid(), b.state(1).mid()}; }

double dist(const std::array<double, 2>& a, const std::array<double, 2>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

}  // namespace

ReferencePlanner::ReferencePlanner(const ReferenceSettings& settings,
                                   const FeedbackSettings& limits)
    : settings_(settings), limits_(limits) {
  auto fail = [](const char* what, double value) {
    std::ostringstream os;
    os << "reference settings: " << what << " (got " << value << ")";
    throw std::invalid_argument(os.str());
  };
  if (!(settings.lookahead_distance_m > 0.0)) {
    fail("lookahead_distance_m must be > 0", settings.lookahead_distance_m);
  }
  if (settings.max_lookahead_boxes < 1) {
    fail("max_lookahead_boxes must be >= 1", static_cast<double>(settings.max_lookahead_boxes));
  }
  if (!(settings.cruise_speed > 0.0)) fail("cruise_speed must be > 0", settings.cruise_speed);
  if (!(settings.max_reference_speed > 0.0)) {
    fail("max_reference_speed must be > 0", settings.max_reference_speed);
  }
  if (!(settings.min_duration_s > 0.0)) fail("min_duration_s must be > 0", settings.min_duration_s);
  if (settings.check_pieces < 1) fail("check_pieces must be >= 1", settings.check_pieces);
  if (settings.cover_pieces < 1) fail("cover_pieces must be >= 1", settings.cover_pieces);
  check_feedback_settings(limits);
}

std::size_t ReferencePlanner::lookahead_target(const Tube& tube, std::size_t from,
                                               const std::array<double, 2>& z) const {
  const std::size_t last = tube.boxes.size() - 1;
  std::size_t j = std::min(from + 1, last);
  const std::size_t cap = std::min(from + settings_.max_lookahead_boxes, last);
  while (j < cap && dist(planar_mid(tube.boxes[j]), z) < settings_.lookahead_distance_m) ++j;
  return j;
}

std::array<double, 2> ReferencePlanner::end_velocity(const Tube& tube, std::size_t from,
                                                     std::size_t target) const {
  const TubeBox& b = tube.boxes[target];
  std::array<double, 2> dir = {b.flat(2).mid(), b.flat(3).mid()};
  double speed = std::hypot(dir[0], dir[1]);
  const bool tube_has_direction = std::isfinite(speed) && speed > 1e-9;
  if (!tube_has_direction) {
    // No usable derivative in the tube: the direction between the two box midpoints.
    const auto a = planar_mid(tube.boxes[from == target && from > 0 ? from - 1 : from]);
    const auto c = planar_mid(b);
    dir = {c[0] - a[0], c[1] - a[1]};
    speed = std::hypot(dir[0], dir[1]);
    if (!(speed > 1e-12)) return {0.0, 0.0};
  }
  double v_ref = settings_.speed_from_tube && tube_has_direction ? speed : settings_.cruise_speed;
  v_ref = std::clamp(std::min(v_ref, settings_.max_reference_speed), limits_.min_speed,
                     limits_.max_speed);
  // At the last box the reference slows to the minimum speed: the robot creeps into the goal and
  // the tracker stops it as soon as its enclosure is inside.
  if (target + 1 == tube.boxes.size()) v_ref = limits_.min_speed;
  return {dir[0] / speed * v_ref, dir[1] / speed * v_ref};
}

SplinePlan ReferencePlanner::plan(const Tube& tube, std::size_t from, const FlatState& x,
                                  double t0_s, bool intersection) const {
  const std::size_t last = tube.boxes.size() - 1;
  const double v0 = std::max(x.v, limits_.min_speed);
  const std::array<double, 2> m0 = {v0 * std::cos(x.theta), v0 * std::sin(x.theta)};
  auto make = [&](const std::array<double, 2>& p1, const std::array<double, 2>& m1) {
    const double mean_speed = std::max(0.5 * (v0 + std::hypot(m1[0], m1[1])), limits_.min_speed);
    const double d = std::max(dist(x.z, p1) / mean_speed, settings_.min_duration_s);
    return HermiteSpline(x.z, m0, p1, m1, d);
  };
  const std::size_t far = lookahead_target(tube, from, x.z);
  if (!intersection) {
    // The furthest endpoint whose spline is consistent with the tube: first the box midpoint (the
    // paper's choice), then the midpoint shifted across the tube's direction by half and by all of
    // the robot's lateral offset (kept inside the box), so that a robot off the centre line is not
    // forced into an S-curve that the tube's heading margin cannot hold.
    for (std::size_t j = far;; --j) {
      const std::array<double, 2> m1 = end_velocity(tube, from, j);
      const std::array<double, 2> mid = planar_mid(tube.boxes[j]);
      const double speed = std::hypot(m1[0], m1[1]);
      const std::array<double, 2> n = speed > 0.0
                                          ? std::array<double, 2>{-m1[1] / speed, m1[0] / speed}
                                          : std::array<double, 2>{0.0, 0.0};
      const double offset = (x.z[0] - mid[0]) * n[0] + (x.z[1] - mid[1]) * n[1];
      for (double f : {0.0, 0.5, 1.0}) {
        const std::array<double, 2> p1 = {
            std::clamp(mid[0] + f * offset * n[0], tube.boxes[j].state(0).lower(),
                       tube.boxes[j].state(0).upper()),
            std::clamp(mid[1] + f * offset * n[1], tube.boxes[j].state(1).lower(),
                       tube.boxes[j].state(1).upper())};
        HermiteSpline s = make(p1, m1);
        if (spline_inside(s, tube, from, j, x.theta)) {
          return SplinePlan{s, t0_s, from, j, false, true};
        }
      }
      if (j <= from + 1) break;
    }
  }
  // The paper's alternative: an endpoint in the intersection of the robot's box and the next.
  const std::size_t j = std::min(from + 1, last);
  const PlanarBox c = intersect(PlanarBox(tube.boxes[from].state.head<2>()),
                                PlanarBox(tube.boxes[j].state.head<2>()));
  const std::array<double, 2> p1 =
      is_empty(c) ? planar_mid(tube.boxes[j]) : std::array<double, 2>{c(0).mid(), c(1).mid()};
  HermiteSpline s = make(p1, end_velocity(tube, from, j));
  const bool ok = spline_inside(s, tube, from, j, x.theta);
  if (ok || intersection) return SplinePlan{s, t0_s, from, j, true, ok};
  // Nothing passes: the lookahead spline, unchecked (the command's validation decides).
  return SplinePlan{make(planar_mid(tube.boxes[far]), end_velocity(tube, from, far)),
                    t0_s,
                    from,
                    far,
                    false,
                    false};
}

bool ReferencePlanner::spline_inside(const HermiteSpline& s, const Tube& tube, std::size_t lo,
                                     std::size_t hi, double theta_ref) const {
  // The robot's box is the furthest one containing it: boxes behind it may hold the spline's start.
  lo = lo > settings_.window_behind ? lo - settings_.window_behind : 0;
  const std::span<const TubeBox> window(tube.boxes.data() + lo, hi - lo + 1);
  const CoverSettings cover{settings_.dims, settings_.cover_pieces};
  const Interval th(theta_ref);
  const Interval c = cos(th);
  const Interval sn = sin(th);
  const int n = settings_.check_pieces;
  for (int k = 0; k < n; ++k) {
    // Each joint is the same double expression for both neighbours and the outer ends are exactly
    // 0 and the duration, so the pieces tile [0, duration].
    const double a = k == 0 ? 0.0 : s.duration() * k / n;
    const double b = k == n - 1 ? s.duration() : s.duration() * (k + 1) / n;
    const Interval piece(a, std::max(a, b));
    const auto p = s.enclose(piece);
    StateBox box;
    box << p[0], p[1], Interval::entire();
    if (settings_.dims == CoverDims::kPose) {
      // Heading relative to theta_ref: no branch cut as long as the spline turns less than pi.
      const auto d = s.enclose_velocity(piece);
      box(2) = th + atan2(c * d[1] - sn * d[0], c * d[0] + sn * d[1]);
    }
    if (!covered_by(box, window, cover)) return false;
  }
  return true;
}

}  // namespace vtt::tracking
