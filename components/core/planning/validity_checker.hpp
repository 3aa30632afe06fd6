#pragma once
/// Injected validity checking (OMPL's StateValidityChecker, but for sets): a checker proves that
/// a whole box of states is acceptable. Sound means: true only if every state of the box is
/// valid; false is always allowed (a box straddling an obstacle edge is "not proved").
#include <memory>
#include <vector>

#include "core/planning/obstacle_index.hpp"
#include "core/tube/tube.hpp"

namespace vtt::planning {

class StateValidityChecker {
 public:
  virtual ~StateValidityChecker() = default;
  /// True only if every state in `box` is valid (box non-empty).
  virtual bool is_valid(const StateBox& box) const = 0;
};

/// A point robot in an axis-aligned world: valid iff (x, y) lies in the workspace and misses
/// every obstacle. Both tests are exact comparisons of interval bounds (no rounding involved):
/// the box projection is inside the closed workspace, and for every obstacle the two boxes are
/// separated along x or along y (closed boxes that only touch count as a collision). The
/// obstacles are looked up in an ObstacleIndex (a bucket grid; kLinear: all of them in order,
/// the reference): the same answers either way, only faster with many obstacles (maps).
class BoxWorldValidityChecker final : public StateValidityChecker {
 public:
  BoxWorldValidityChecker(PlanarBox workspace, std::vector<PlanarBox> obstacles,
                          ObstacleSearch search = ObstacleSearch::kGrid);
  bool is_valid(const StateBox& box) const override;
  /// Same test for a planar box.
  bool is_valid_planar(const Interval& x, const Interval& y) const;

  const PlanarBox& workspace() const { return workspace_; }
  const std::vector<PlanarBox>& obstacles() const { return obstacles_; }
  ObstacleSearch search() const { return index_.search(); }

 private:
  PlanarBox workspace_;
  std::vector<PlanarBox> obstacles_;
  ObstacleIndex index_;
};

}  // namespace vtt::planning
