#pragma once
/// A proof that a goal cannot be reached: an interval paving of the workspace (x, y) into boxes
/// that are certainly blocked or possibly free, and the components of touching possibly free
/// boxes (planning/README.md gives the argument and how the box-RRT uses it).
///
/// The paths in question: continuous curves p(s) in the plane such that every box p(s) +- growth
/// (closed, per axis) lies in the workspace and misses every obstacle. A paving box is blocked
/// when no point of it can be on such a path: it lies inside one obstacle grown by the growth, or
/// it misses the workspace shrunk by the growth. Grown and shrunk bounds are rounded to the side of
/// less growth, so "blocked" is proved; every other box counts as possibly free. Such a path
/// starts in a possibly free box that meets the start region and never leaves the union of the
/// possibly free boxes touching each other (closed boxes: a shared corner counts), so if no such
/// component meets the goal region, no path joins start and goal: kSeparated.
///
///   ConnectivityQuery q{workspace, obstacles, {0.25, 0.25}, start_xy, goal_xy};
///   if (pave_connectivity(q).verdict == Connectivity::kSeparated) { /* proved unreachable */ }
#include <cstddef>
#include <vector>

#include "core/planning/obstacle_index.hpp"
#include "core/tube/tube.hpp"

namespace vtt::planning {

/// Half-widths [m] of the box that must stay clear around every point of a path.
struct PlanarGrowth {
  double x = 0, y = 0;
};

struct ConnectivityQuery {
  PlanarBox workspace;  ///< bounded, positive width along both axes
  std::vector<PlanarBox> obstacles;
  PlanarGrowth growth;  ///< finite, >= 0
  PlanarBox start;      ///< a path starts somewhere in here
  PlanarBox goal;       ///< and ends somewhere in here
};

/// The cost bound of the paving.
struct PavingLimits {
  /// Boxes are bisected down to 1 / 2^max_depth of the workspace's width along each axis
  /// (1..20; lowered when the doubles cannot split the workspace that finely).
  int max_depth = 10;
  /// Boxes classified over all rounds (depths 4, 6, ... max_depth) before giving up.
  std::size_t cell_budget = 400000;
};

enum class Connectivity {
  kSeparated,  ///< proved: no such path joins the start region to the goal region
  /// Boxes clear of every grown obstacle (a margin of rounding aside) touch from start to goal:
  /// no paving can separate them (not a proof that a path exists).
  kJoined,
  kUnknown,  ///< neither, at the finest depth or when the cell budget ran out
};

struct ConnectivityResult {
  Connectivity verdict = Connectivity::kUnknown;
  std::size_t boxes = 0;  ///< boxes of the last paving (its leaves)
  std::size_t cells = 0;  ///< boxes classified over all rounds (what the budget counts)
  int depth = 0;          ///< bisection depth of the last paving
  double elapsed_s = 0;   ///< wall-clock time (for reports, never for decisions)
};

/// Paves at depths 4, 6, ... up to limits.max_depth and stops at the first depth that separates
/// or joins start and goal. Throws std::invalid_argument on a query outside its preconditions.
/// `search`: how the grown obstacles are looked up (same result either way; kLinear for
/// comparisons).
ConnectivityResult pave_connectivity(const ConnectivityQuery& query,
                                     const PavingLimits& limits = {},
                                     ObstacleSearch search = ObstacleSearch::kGrid);

}  // namespace vtt::planning
