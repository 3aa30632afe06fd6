#include "core/planning/validity_checker.hpp"

#include <utility>

namespace vtt::planning {

BoxWorldValidityChecker::BoxWorldValidityChecker(PlanarBox workspace,
                                                 std::vector<PlanarBox> obstacles,
                                                 ObstacleSearch search)
    : workspace_(std::move(workspace)),
      obstacles_(std::move(obstacles)),
      index_(obstacles_, search) {}

bool BoxWorldValidityChecker::is_valid(const StateBox& box) const {
  if (is_empty(box)) return false;
  return is_valid_planar(box(0), box(1));
}

bool BoxWorldValidityChecker::is_valid_planar(const Interval& x, const Interval& y) const {
  if (x.is_empty() || y.is_empty()) return false;
  if (!x.subset_of(workspace_(0)) || !y.subset_of(workspace_(1))) return false;
  // Disjoint iff strictly separated along one axis (closed boxes): for every obstacle o,
  // !(x.intersects(o(0)) && y.intersects(o(1))); an empty obstacle meets nothing.
  return !index_.meets_any(x, y);
}

}  // namespace vtt::planning
