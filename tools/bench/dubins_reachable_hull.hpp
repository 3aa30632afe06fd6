#pragma once
// Exact interval hull of the reachable set of the Dubins car at time t, for constant speed v,
// turn rate u in [u_lo, u_hi], and initial state in a box (the benchmark's reference).
//
// With w = u t / 2: x(t) = x0 + v t sinc(w) cos(theta0 + w), y(t) = y0 + v t sinc(w) sin(...).
// x0 and y0 enter additively, so their extremes are the box ends. For a fixed u the extremes
// over theta0 in an interval are exact (endpoints plus interior critical angles k pi / 2).
// Over u (when it is an interval) the one-dimensional extremes are found by dense sampling
// followed by golden-section refinement around the best samples (accurate to ~1e-12 relative
// for these smooth functions; documented as a sampled reference, not a validated one).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace vtt::bench {

struct Range {
  double lo;
  double hi;
};

/// Range of c * f(theta) over theta in [a, b], f = cos (which = 0) or sin (which = 1), c >= 0.
inline Range trig_range(double c, double a, double b, int which) {
  auto f = [which](double th) { return which == 0 ? std::cos(th) : std::sin(th); };
  double lo = std::min(f(a), f(b));
  double hi = std::max(f(a), f(b));
  // Critical points of cos: k pi; of sin: pi/2 + k pi.
  const double offset = which == 0 ? 0.0 : std::numbers::pi / 2;
  for (double k = std::ceil((a - offset) / std::numbers::pi); k * std::numbers::pi + offset <= b;
       k += 1.0) {
    const double v = f(k * std::numbers::pi + offset);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {c * lo, c * hi};
}

inline double sinc(double w) { return std::fabs(w) < 1e-8 ? 1.0 - w * w / 6.0 : std::sin(w) / w; }

/// Range of the displacement component (0: x, 1: y) over theta0 in [th_lo, th_hi], for one u.
inline Range displacement_range(int comp, double v, double u, double t, double th_lo,
                                double th_hi) {
  const double w = u * t / 2.0;
  const double chord = v * t * sinc(w);
  const Range r = trig_range(std::fabs(chord), th_lo + w, th_hi + w, comp);
  return chord >= 0 ? r : Range{-r.hi, -r.lo};
}

/// Extreme over u in [u_lo, u_hi] of g(u) (sign = +1: max, -1: min of sign * g).
template <class G>
double extreme_over(G g, double u_lo, double u_hi, double sign) {
  if (u_lo == u_hi) return g(u_lo);
  constexpr int kSamples = 4001;
  double best = -INFINITY;
  int best_i = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double u = u_lo + (u_hi - u_lo) * i / (kSamples - 1);
    const double val = sign * g(u);
    if (val > best) {
      best = val;
      best_i = i;
    }
  }
  // Golden-section refinement in the two cells around the best sample.
  double a = u_lo + (u_hi - u_lo) * std::max(0, best_i - 1) / (kSamples - 1);
  double b = u_lo + (u_hi - u_lo) * std::min(kSamples - 1, best_i + 1) / (kSamples - 1);
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 100; ++it) {
    const double c = b - phi * (b - a);
    const double d = a + phi * (b - a);
    if (sign * g(c) > sign * g(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  return std::max(best, sign * g((a + b) / 2.0)) * sign;
}

/// Hull widths [x, y, theta] of the reachable set at time t.
inline std::array<double, 3> reachable_hull_widths(double x_lo, double x_hi, double y_lo,
                                                   double y_hi, double th_lo, double th_hi,
                                                   double v, double u_lo, double u_hi, double t) {
  std::array<double, 3> w{};
  const double box[2] = {x_hi - x_lo, y_hi - y_lo};
  for (int comp = 0; comp < 2; ++comp) {
    auto hi = [&](double u) { return displacement_range(comp, v, u, t, th_lo, th_hi).hi; };
    auto lo = [&](double u) { return displacement_range(comp, v, u, t, th_lo, th_hi).lo; };
    w[comp] = box[comp] + extreme_over(hi, u_lo, u_hi, 1.0) - extreme_over(lo, u_lo, u_hi, -1.0);
  }
  w[2] = (th_hi - th_lo) + (u_hi - u_lo) * t;
  return w;
}

}  // namespace vtt::bench
