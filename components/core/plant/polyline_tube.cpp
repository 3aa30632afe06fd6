#include "core/plant/polyline_tube.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vtt::plant {

namespace {

/// Arc-length parametrisation of the polyline with unwrapped segment headings.
struct Path {
  std::vector<double> s;        // arc length at each waypoint
  std::vector<double> heading;  // heading of segment i (unwrapped)
  const std::vector<Eigen::Vector2d>* pts;

  Eigen::Vector2d point(double at, double* head) const {
    std::size_t i = 0;
    while (i + 2 < s.size() && at > s[i + 1]) ++i;
    const double f = (at - s[i]) / (s[i + 1] - s[i]);
    *head = heading[i];
    return (*pts)[i] + f * ((*pts)[i + 1] - (*pts)[i]);
  }
  std::pair<double, double> heading_range(double lo, double hi) const {
    double a = 1e300, b = -1e300;
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      if (s[i + 1] < lo || s[i] > hi) continue;
      a = std::min(a, heading[i]);
      b = std::max(b, heading[i]);
    }
    return {a, b};
  }
};

Path make_path(const std::vector<Eigen::Vector2d>& w) {
  Path p;
  p.pts = &w;
  p.s.push_back(0.0);
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const Eigen::Vector2d d = w[i + 1] - w[i];
    if (!(d.norm() > 0.0)) throw std::invalid_argument("polyline tube: repeated waypoint");
    double h = std::atan2(d.y(), d.x());
    if (!p.heading.empty()) {  // unwrap against the previous segment
      while (h - p.heading.back() > M_PI) h -= 2 * M_PI;
      while (h - p.heading.back() < -M_PI) h += 2 * M_PI;
    }
    p.heading.push_back(h);
    p.s.push_back(p.s.back() + d.norm());
  }
  return p;
}

}  // namespace

Tube make_polyline_tube(const PolylineTubeSpec& spec) {
  if (spec.waypoints.size() < 2 || !(spec.half_width_m > 0) || !(spec.half_length_m > 0) ||
      !(spec.spacing_m > 0) || !(spec.heading_window_m >= 0) || !(spec.heading_margin_rad >= 0) ||
      !(spec.speed_m_s > 0)) {
    throw std::invalid_argument("polyline tube: need >= 2 waypoints and positive sizes");
  }
  const Path path = make_path(spec.waypoints);
  const double total = path.s.back();
  const int n = static_cast<int>(std::ceil(total / spec.spacing_m));
  Tube tube;
  for (int k = 0; k <= n; ++k) {
    const double at = std::min(k * spec.spacing_m, total);
    double h = 0.0;
    const Eigen::Vector2d c = path.point(at, &h);
    const double ext_x =
        std::fabs(std::cos(h)) * spec.half_length_m + std::fabs(std::sin(h)) * spec.half_width_m;
    const double ext_y =
        std::fabs(std::sin(h)) * spec.half_length_m + std::fabs(std::cos(h)) * spec.half_width_m;
    const auto [h_lo, h_hi] =
        path.heading_range(at - spec.heading_window_m, at + spec.heading_window_m);
    TubeBox b;
    b.time = Interval(std::max(0.0, (at - spec.half_length_m) / spec.speed_m_s),
                      (at + spec.half_length_m) / spec.speed_m_s);
    const Interval theta(h_lo - spec.heading_margin_rad, h_hi + spec.heading_margin_rad);
    b.state << Interval(c.x() - ext_x, c.x() + ext_x), Interval(c.y() - ext_y, c.y() + ext_y),
        theta;
    // The flat derivative of the planned motion along the path (heading of the sample point).
    b.flat << b.state(0), b.state(1), Interval(spec.speed_m_s * std::cos(h)),
        Interval(spec.speed_m_s * std::sin(h));
    tube.boxes.push_back(b);
  }
  return tube;
}

StateBox goal_at_end(const PolylineTubeSpec& spec, double h_m) {
  const Eigen::Vector2d e = spec.waypoints.back();
  StateBox g;
  g << Interval(e.x() - h_m, e.x() + h_m), Interval(e.y() - h_m, e.y() + h_m), Interval::entire();
  return g;
}

}  // namespace vtt::plant
