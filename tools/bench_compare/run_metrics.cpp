#include "bench_compare/run_metrics.hpp"

#include <algorithm>

#include "core/plant/closed_loop.hpp"

namespace vtt::bench_compare {

RunMetrics::RunMetrics(const World& world, double path_every_s)
    : world_(world), path_every_s_(path_every_s) {}

void RunMetrics::observe(double t, const Eigen::Vector3d& x) {
  ++m_.points;
  // The closed loop's own measure of "in the tube" (plant::tube_margin), for both readings.
  const double pose = plant::tube_margin(world_.tube, x, tracking::CoverDims::kPose, pose_hint_);
  const double position =
      plant::tube_margin(world_.tube, x, tracking::CoverDims::kPosition, position_hint_);
  m_.min_position_margin = std::min(m_.min_position_margin, position);
  if (pose < 0.0) {
    ++m_.pose_exits;
    if (m_.first_exit_s < 0.0) m_.first_exit_s = t;
    if (!outside_) m_.exit_marks.emplace_back(x[0], x[1]);
  }
  outside_ = pose < 0.0;
  if (position < 0.0) ++m_.position_exits;
  const std::vector<TubeBox>& boxes = world_.tube.boxes;
  while (time_lo_ < boxes.size() && boxes[time_lo_].time.upper() < t) ++time_lo_;
  bool in_time = false;
  for (std::size_t k = time_lo_; k < boxes.size() && boxes[k].time.lower() <= t && !in_time; ++k) {
    in_time = boxes[k].time.contains(t) && contains(boxes[k].state, x);
  }
  if (!in_time) ++m_.time_indexed_exits;
  bool hit = !world_.workspace(0).contains(x[0]) || !world_.workspace(1).contains(x[1]);
  for (const PlanarBox& o : world_.obstacles) {
    hit = hit || (x[0] > o(0).lower() && x[0] < o(0).upper() && x[1] > o(1).lower() &&
                  x[1] < o(1).upper());
  }
  if (hit) ++m_.collisions;
  if (path_every_s_ > 0.0 && t >= next_path_s_) {
    m_.path.emplace_back(x[0], x[1]);
    next_path_s_ = t + path_every_s_;
  }
}

}  // namespace vtt::bench_compare
