#pragma once
/// The planner's result: the status, the tube and, for each tree edge on the path, the control
/// that produced it (the tube's open-loop certificate).
///
/// What a tube box means (mode kTrackingMargin, the default). Edge i starts at time t_i from
/// the margin box B_i = n_i +- margin around the nominal state n_i (B_0 also contains the initial
/// box). Its boxes are the validated a priori enclosures over each integration step: for every
/// state in B_i at t_i, the edge's command (v_i, u_i) applied with ANY admissible actuation
/// disturbance keeps the state inside the step's box for the whole step time interval, and every
/// such box is proved (interval test) inside the workspace and disjoint from every obstacle.
/// What it does NOT guarantee: the end of edge i is not inside B_{i+1} (the open-loop enclosure
/// grows by the disturbance); the tracker must bring the robot back within the margin of the
/// nominal n_{i+1} by t_{i+1}, and it proves that itself for each command it sends. So the tube is
/// a chain of per-edge open-loop guarantees, not one open-loop guarantee from the initial box.
/// The boxes contain the tracking region: at time t in edge i, every state with heading within
/// margin.theta of the nominal heading and position within margin.xy - v t margin.theta of the
/// nominal position is in the box (flow of B_i), so a tracker holding its margin stays inside.
///
/// Mode kOpenLoop: the child box is the end enclosure itself (B_{i+1} = X_i(t_end)), so the whole
/// tube is one open-loop guarantee from the initial box under the recorded controls (the boxes
/// grow along the path; usable for short paths, and what the Monte Carlo test checks end to end).
///
/// The last tube box, with a point time interval [t_f, t_f], is the end enclosure (hulled with
/// the final margin box in kTrackingMargin); it lies inside the goal.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/planning/edge_propagator.hpp"
#include "core/planning/free_space_paving.hpp"
#include "core/planning/planner_status.hpp"
#include "core/tube/tube.hpp"

namespace vtt::planning {

/// One edge of the solution path: the open-loop certificate of tube boxes
/// [first_box, first_box + box_count).
struct PlanEdge {
  Control command;
  double t_start = 0;  ///< seconds since the tube's time origin
  double step_s = 0;   ///< duration of each integration step
  Eigen::Vector3d nominal_start = Eigen::Vector3d::Zero();
  StateBox start_box;  ///< every state in here at t_start is certified
  int first_box = 0;
  int box_count = 0;
  /// True if the previous edge's end enclosure lies inside start_box, i.e. the certificate chains
  /// open-loop from the initial box up to here (always true for the first edge).
  bool chained = false;
};

struct PlannerProgress {
  std::uint64_t iterations = 0;
  std::size_t tree_size = 0;
  /// Smallest planar distance [m] from a tree node's nominal position to the goal box.
  double best_distance_to_goal = 0;
};

struct PlanResult {
  PlannerStatus status = PlannerStatus::kTimeout;
  /// Human-readable reason for a non-solved status (empty when solved).
  std::string message;
  Tube tube;                           ///< empty unless solved
  std::vector<PlanEdge> edges;         ///< empty unless solved
  PlannerProgress progress;            ///< at the end of the search
  std::uint64_t edges_integrated = 0;  ///< validated edge integrations attempted
  double elapsed_s = 0;  ///< wall-clock search time (for reports, never for decisions)
  /// The free-space paving run before the search (absent when the planner cannot prove
  /// unsolvability: a checker other than BoxWorldValidityChecker, or a zero tracking margin).
  std::optional<ConnectivityResult> connectivity;
};

}  // namespace vtt::planning
