#include "bench_compare/pure_pursuit.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vtt::bench_compare {

void check_pure_pursuit_settings(const PurePursuitSettings& s) {
  auto positive = [](const char* name, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      std::ostringstream os;
      os << "pure pursuit: " << name << " must be finite and > 0 (got " << v << ")";
      throw std::invalid_argument(os.str());
    }
  };
  positive("lookahead_m", s.lookahead_m);
  positive("desired_speed", s.desired_speed);
  positive("regulated_min_radius_m", s.regulated_min_radius_m);
  positive("approach_dist_m", s.approach_dist_m);
  positive("min_speed", s.min_speed);
  positive("max_turn_rate", s.max_turn_rate);
  if (!(s.max_speed >= s.min_speed) || !std::isfinite(s.max_speed)) {
    std::ostringstream os;
    os << "pure pursuit: max_speed must be finite and >= min_speed (got " << s.max_speed << ")";
    throw std::invalid_argument(os.str());
  }
}

PursuitPath::PursuitPath(std::vector<Eigen::Vector2d> points) : points_(std::move(points)) {
  if (points_.size() < 2) throw std::invalid_argument("pure pursuit: the path needs >= 2 points");
}

Eigen::Vector2d PursuitPath::lookahead_point(const Eigen::Vector2d& p, double lookahead_m) {
  // Closest point, forward from the progress, within a lookahead plus a metre of path (Nav2
  // prunes the path the same way: the robot cannot jump to a later part of a path that folds).
  const std::size_t n = points_.size() - 1;
  double best = 1e300, searched = 0.0;
  std::size_t best_seg = segment_;
  double best_along = along_;
  for (std::size_t k = segment_; k < n && searched <= lookahead_m + 1.0; ++k) {
    const Eigen::Vector2d a = points_[k], d = points_[k + 1] - a;
    const double len2 = d.squaredNorm();
    const double lo = k == segment_ ? along_ : 0.0;
    const double f = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, lo, 1.0) : lo;
    const double dist = (a + f * d - p).norm();
    if (dist < best) {
      best = dist;
      best_seg = k;
      best_along = f;
    }
    searched += std::sqrt(len2) * (1.0 - lo);
  }
  segment_ = best_seg;
  along_ = best_along;
  // Off the path by more than the lookahead: steer to the closest point (Nav2: the first pose at
  // least the lookahead away).
  if (best >= lookahead_m) {
    return points_[segment_] + along_ * (points_[segment_ + 1] - points_[segment_]);
  }
  // From the closest point on, the first crossing of the circle |q - p| = lookahead_m.
  for (std::size_t k = segment_; k < n; ++k) {
    const Eigen::Vector2d a = points_[k], d = points_[k + 1] - a;
    const double lo = k == segment_ ? along_ : 0.0;
    if ((points_[k + 1] - p).norm() < lookahead_m) continue;  // the segment ends inside
    // |a + f d - p|^2 = L^2: the larger root in [lo, 1] (the segment leaves the circle there).
    const Eigen::Vector2d w = a - p;
    const double qa = d.squaredNorm(), qb = 2.0 * w.dot(d),
                 qc = w.squaredNorm() - lookahead_m * lookahead_m;
    const double disc = qb * qb - 4.0 * qa * qc;
    if (qa <= 0.0 || disc < 0.0) continue;
    const double f = std::clamp((-qb + std::sqrt(disc)) / (2.0 * qa), lo, 1.0);
    return a + f * d;
  }
  return points_.back();
}

double PursuitPath::remaining_m() const {
  const std::size_t n = points_.size() - 1;
  double r = (1.0 - along_) * (points_[segment_ + 1] - points_[segment_]).norm();
  for (std::size_t k = segment_ + 1; k < n; ++k) r += (points_[k + 1] - points_[k]).norm();
  return r;
}

double pursuit_curvature(const Eigen::Vector3d& pose, const Eigen::Vector2d& target) {
  const double dx = target.x() - pose.x(), dy = target.y() - pose.y();
  const double d2 = dx * dx + dy * dy;
  if (!(d2 > 0.0)) return 0.0;
  const double lateral = -std::sin(pose.z()) * dx + std::cos(pose.z()) * dy;
  return 2.0 * lateral / d2;
}

double regulated_speed(const PurePursuitSettings& s, double kappa, double remaining_m) {
  double v = s.desired_speed;
  const double radius = std::abs(kappa) > 0.0 ? 1.0 / std::abs(kappa) : 1e300;
  if (radius < s.regulated_min_radius_m) v *= radius / s.regulated_min_radius_m;
  if (remaining_m < s.approach_dist_m) v *= std::max(remaining_m, 0.0) / s.approach_dist_m;
  return v;
}

tracking::Control limited_command(const PurePursuitSettings& s, double speed, double kappa) {
  double v = std::clamp(speed, s.min_speed, s.max_speed);
  if (std::abs(v * kappa) > s.max_turn_rate) {
    v = std::max(s.min_speed, s.max_turn_rate / std::abs(kappa));
  }
  return {v, std::clamp(v * kappa, -s.max_turn_rate, s.max_turn_rate)};
}

}  // namespace vtt::bench_compare
