#include "core/tracking/tube_locator.hpp"

#include <algorithm>

namespace vtt::tracking {

namespace {
bool contains_box(const StateBox& tube, const StateBox& b, int n) {
  for (int i = 0; i < n; ++i) {
    if (!b(i).subset_of(tube(i))) return false;
  }
  return true;
}
bool contains_point(const StateBox& tube, const StateBox& b, int n) {
  for (int i = 0; i < n; ++i) {
    if (!tube(i).contains(b(i).mid())) return false;
  }
  return true;
}
}  // namespace

std::optional<std::size_t> TubeLocator::locate(const Tube& tube, const StateBox& box) {
  if (tube.boxes.empty() || is_empty(box)) return std::nullopt;
  const int n = settings_.dims == CoverDims::kPose ? 3 : 2;
  const std::size_t last = tube.boxes.size() - 1;
  const std::size_t lo = current_ > 0 ? std::min(current_ - 1, last) : 0;
  const std::size_t hi = std::min(current_ + settings_.window_ahead, last);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t k = hi + 1; k-- > lo;) {
      const StateBox& t = tube.boxes[k].state;
      if (pass == 0 ? contains_box(t, box, n) : contains_point(t, box, n)) {
        current_ = k;
        return k;
      }
    }
  }
  return std::nullopt;
}

}  // namespace vtt::tracking
