#pragma once
/// The spline part of Algorithm 1 (lines 1.4 - 1.6): the endpoint in the tube ahead of the robot,
/// the cubic Hermite spline from the robot's flat output to it, and the check of the spline's
/// enclosure inside the union of the boxes it spans.
///
/// Endpoint: the paper takes the midpoint of the next box. Planner tubes have one box per
/// integration step, so the next box can be a few centimetres ahead; we look ahead along the tube
/// until the box midpoint is at least `lookahead_distance_m` away (at most `max_lookahead_boxes`
/// boxes), so that the spline has a useful length. The end derivative points along the tube
/// (the midpoint of the box's flat derivative, else the direction between box midpoints) with
/// the reference speed.
///
/// The check is done in the state space of the tube, (x, y, theta), not in position only: the
/// paper checks the spline in the flat boxes [z_d]_i u [z_d]_{i+1}, which include z'; we check the
/// direction of z' (the heading theta = atan2(z2', z1'), enclosed over each time piece) against
/// the tube's heading intervals and leave its magnitude free (the robot's speed legitimately
/// differs from the planner's). A spline that passes is consistent with the tube's headings, so
/// following it does not push the robot out through a heading bound. Planner tubes turn sharply
/// and bound the heading tightly (tracking margin 0.15 rad), so the endpoint is chosen as the
/// furthest box (up to the lookahead) whose spline passes; if none does, the endpoint moves to the
/// midpoint of the intersection of the robot's box and the next one (the paper's rule), checked
/// the same way; if that fails too, the lookahead spline is used unchecked (it is only a
/// reference: the validated integration of the command decides) and the failure is reported.
#include <cstddef>
#include <optional>

#include "core/tracking/flat_feedback.hpp"
#include "core/tracking/hermite_spline.hpp"
#include "core/tracking/tube_cover.hpp"
#include "core/tube/tube.hpp"

namespace vtt::tracking {

struct ReferenceSettings {
  double lookahead_distance_m = 0.3;     ///< > 0
  std::size_t max_lookahead_boxes = 12;  ///< >= 1
  double cruise_speed = 0.3;             ///< [m/s] reference speed when the tube gives none
  bool speed_from_tube = true;           ///< use the tube's flat derivative magnitude as speed
  /// Cap on the reference speed [m/s] (> 0). Planner tubes may run at the actuator's top speed;
  /// tracking them slower keeps turning authority (max_turn_rate / v) in reserve to correct errors
  /// within the tube's heading margin (at the planner's 1 m/s the robot can get stuck, safely, in
  /// a sharp turn of the reference tube; BENCHMARKS.md, "Figures behind code comments").
  double max_reference_speed = 0.6;
  double min_duration_s = 0.2;        ///< > 0: shortest spline
  int check_pieces = 8;               ///< time pieces of the enclosure check (>= 1)
  int cover_pieces = 32;              ///< box budget per piece (tube_cover.hpp)
  CoverDims dims = CoverDims::kPose;  ///< kPose: the heading is checked too
  std::size_t window_behind = 8;      ///< boxes behind the robot's box the spline may use
};

/// A spline with its time origin and where it leads.
struct SplinePlan {
  HermiteSpline spline;
  double t0_s = 0.0;                   ///< absolute time of the spline's start
  std::size_t from_box = 0;            ///< the robot's box when planned
  std::size_t target_box = 0;          ///< the endpoint's box
  bool intersection_endpoint = false;  ///< endpoint in the intersection (paper's fallback)
  bool enclosure_checked = false;      ///< the spline's enclosure is inside the union
};

class ReferencePlanner {
 public:
  /// Throws std::invalid_argument naming the offending value.
  ReferencePlanner(const ReferenceSettings& settings, const FeedbackSettings& limits);

  /// Plans from the robot (flat state x at time t0_s, in box `from`). `intersection` forces the
  /// paper's alternative endpoint. Preconditions: from < tube.boxes.size().
  SplinePlan plan(const Tube& tube, std::size_t from, const FlatState& x, double t0_s,
                  bool intersection = false) const;

  /// True if the spline's enclosure over its duration lies in the union of boxes [lo, hi]:
  /// position, and with dims kPose the heading too, unwrapped around theta_ref [rad] (the robot's
  /// heading: the spline's heading is enclosed as theta_ref + the angle of P' relative to it).
  bool spline_inside(const HermiteSpline& s, const Tube& tube, std::size_t lo, std::size_t hi,
                     double theta_ref) const;

  const ReferenceSettings& settings() const noexcept { return settings_; }

 private:
  std::size_t lookahead_target(const Tube& tube, std::size_t from,
                               const std::array<double, 2>& z) const;
  std::array<double, 2> end_velocity(const Tube& tube, std::size_t from, std::size_t target) const;

  ReferenceSettings settings_;
  FeedbackSettings limits_;
};

}  // namespace vtt::tracking
