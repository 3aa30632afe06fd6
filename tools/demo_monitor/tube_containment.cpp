#include "demo_monitor/tube_containment.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vtt::demo {

namespace {

constexpr std::size_t kBehind = 8;
constexpr std::size_t kAhead = 32;

bool inside(const msg::Interval& i, double v) { return i.lower <= v && v <= i.upper; }

/// theta moved by whole turns to the turn nearest to the interval's middle.
double nearest_turn(const msg::Interval& i, double theta) {
  const double two_pi = 2.0 * std::numbers::pi;
  const double middle = 0.5 * (i.lower + i.upper);
  if (!std::isfinite(middle)) return theta;
  return theta + two_pi * std::round((middle - theta) / two_pi);
}

}  // namespace

TubeContainment::TubeContainment(const msg::Tube& tube) : tube_(tube) {}

double TubeContainment::box_margin(std::size_t i, double x, double y, double theta) const {
  const msg::StateBox& b = tube_.boxes[i].state;
  if (!inside(b.x, x) || !inside(b.y, y)) return -1.0;
  if (!inside(b.theta, theta) && !inside(b.theta, nearest_turn(b.theta, theta))) return -1.0;
  return std::min({x - b.x.lower, b.x.upper - x, y - b.y.lower, b.y.upper - y});
}

Containment TubeContainment::search(std::size_t lo, std::size_t hi, double x, double y,
                                    double theta) const {
  Containment c;
  for (std::size_t i = lo; i < hi; ++i) {
    const double m = box_margin(i, x, y, theta);
    if (m < 0.0) continue;
    c.box = i;  // the largest index wins
    c.margin_m = std::max(c.margin_m, m);
  }
  return c;
}

Containment TubeContainment::locate(double x, double y, double theta) {
  const std::size_t n = tube_.boxes.size();
  const std::size_t lo = hint_ > kBehind ? hint_ - kBehind : 0;
  const std::size_t hi = std::min(n, hint_ + kAhead);
  Containment c = search(lo, hi, x, y, theta);
  if (!c.box) c = search(0, n, x, y, theta);
  if (c.box) hint_ = *c.box;
  return c;
}

double distance_to_goal(const msg::StateBox& goal, double x, double y) {
  const double dx = std::max({goal.x.lower - x, 0.0, x - goal.x.upper});
  const double dy = std::max({goal.y.lower - y, 0.0, y - goal.y.upper});
  return std::hypot(dx, dy);
}

}  // namespace vtt::demo
