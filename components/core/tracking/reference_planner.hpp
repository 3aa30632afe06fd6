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
/// the reference speed. If the spline's enclosure is not inside the union of the boxes from the
/// robot's box to the endpoint's, the endpoint moves to the midpoint of the intersection of the
/// robot's box and the next one (the paper's rule), which is then checked in that union.
#include <cstddef>
#include <optional>

#include "core/tracking/flat_feedback.hpp"
#include "core/tracking/hermite_spline.hpp"
#include "core/tube/tube.hpp"

namespace vtt::tracking {

struct ReferenceSettings {
  double lookahead_distance_m = 0.3;     ///< > 0
  std::size_t max_lookahead_boxes = 12;  ///< >= 1
  double cruise_speed = 0.3;             ///< [m/s] reference speed when the tube gives none
  bool speed_from_tube = true;           ///< use the tube's flat derivative magnitude as speed
  double min_duration_s = 0.2;           ///< > 0: shortest spline
  int check_pieces = 8;                  ///< time pieces of the enclosure check (>= 1)
  int cover_pieces = 32;                 ///< box budget per piece (tube_cover.hpp)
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

  /// True if the spline's position enclosure over its duration lies in the union of the planar
  /// projections of boxes [lo, hi].
  bool spline_inside(const HermiteSpline& s, const Tube& tube, std::size_t lo,
                     std::size_t hi) const;

  const ReferenceSettings& settings() const noexcept { return settings_; }

 private:
  std::size_t lookahead_target(const Tube& tube, std::size_t from,
                               const std::array<double, 2>& z) const;
  std::array<double, 2> end_velocity(const Tube& tube, std::size_t from, std::size_t target) const;

  ReferenceSettings settings_;
  FeedbackSettings limits_;
};

}  // namespace vtt::tracking
