#pragma once
// Test-only sampling for the Monte Carlo soundness tests: start states that include every corner
// and every face of the start box as well as its interior, and disturbances at their bounds
// (switching between them) as well as inside. The extremes of a flow over a box are usually
// reached from its boundary and under bang-bang inputs, which uniform sampling of the interior
// almost never visits.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "core/interval/box.hpp"

namespace vtt::test {

/// Default number of points per face of the box (one component at a bound, the others uniform).
inline constexpr int kPointsPerFace = 8;

/// Number of boundary samples of box_sample for a box of n components: the 2^n corners and
/// per_face points on each of the 2n faces. Run at least this many samples to cover them.
inline long boundary_samples(int n, int per_face = kPointsPerFace) {
  return (1L << n) + 2L * n * per_face;
}

/// A uniform value in the finite interval x, clamped into it against rounding.
inline double uniform_in(const Interval& x, std::mt19937_64& rng) {
  const double r = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  return std::clamp(x.lower() + r * (x.upper() - x.lower()), x.lower(), x.upper());
}

/// The s-th sample (s >= 0) of a finite, non-empty box: for s < 2^n corner s (bit i of s picks
/// the upper bound of component i); then per_face points on each of the 2n faces (face f:
/// component f / 2 at its lower or upper bound, the others uniform); then uniform interior
/// points. Components are doubles of the box, converted exactly to Scalar.
template <typename Scalar, int N>
Eigen::Matrix<Scalar, N, 1> box_sample(const IBox<N>& box, long s, std::mt19937_64& rng,
                                       int per_face = kPointsPerFace) {
  const int n = static_cast<int>(box.size());
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(box(i).lower()) || !std::isfinite(box(i).upper()) ||
        !(box(i).lower() <= box(i).upper())) {
      throw std::invalid_argument("box_sample: needs a finite non-empty box");
    }
  }
  Eigen::Matrix<Scalar, N, 1> x(n);
  const long corners = 1L << n;
  if (s < corners) {
    for (int i = 0; i < n; ++i) x(i) = ((s >> i) & 1) ? box(i).upper() : box(i).lower();
    return x;
  }
  for (int i = 0; i < n; ++i) x(i) = uniform_in(box(i), rng);
  const long face = (s - corners) / per_face;
  if (face < 2L * n) {
    const int i = static_cast<int>(face / 2);
    x(i) = face % 2 ? box(i).upper() : box(i).lower();
  }
  return x;
}

/// What Monte Carlo run `run` samples: the boundary samples of an n-box `rounds` times over, one
/// disturbance pattern per round (pattern = round), then interior samples with the patterns in
/// turn (pattern = run).
struct RunPlan {
  long sample;   ///< index for box_sample
  long pattern;  ///< for draw_for_run, and for any pattern of the test's own
};
inline RunPlan run_plan(long run, int n, int rounds, int per_face = kPointsPerFace) {
  const long boundary = boundary_samples(n, per_face);
  if (run < rounds * boundary) return {run % boundary, run / boundary};
  return {run, run};
}

/// How a disturbance is drawn at each switch.
enum class DisturbanceDraw {
  kBounds,  ///< -bound or +bound at random: bang-bang, switching at the bounds
  kInside,  ///< uniform in [-bound, bound]
  kMixed,   ///< at a bound (either sign) with probability 0.8, uniform inside otherwise
};

/// The three draws in turn (run r uses draw_for_run(r)), so that every Monte Carlo test runs
/// each of them.
inline DisturbanceDraw draw_for_run(long run) {
  constexpr DisturbanceDraw kAll[] = {DisturbanceDraw::kBounds, DisturbanceDraw::kInside,
                                      DisturbanceDraw::kMixed};
  return kAll[run % 3];
}

/// A value in [-bound, bound] (bound >= 0) drawn as `how` says.
inline double draw_disturbance(double bound, DisturbanceDraw how, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const bool at_bound =
      how == DisturbanceDraw::kBounds || (how == DisturbanceDraw::kMixed && unit(rng) < 0.8);
  if (at_bound) return unit(rng) < 0.5 ? -bound : bound;
  return uniform_in(Interval(-bound, bound), rng);
}

/// A value of the interval x drawn like a disturbance: an endpoint, or uniform inside.
inline double draw_in(const Interval& x, DisturbanceDraw how, std::mt19937_64& rng) {
  const double r = draw_disturbance(1.0, how, rng);  // -1, 1 or inside
  if (r == -1.0) return x.lower();
  if (r == 1.0) return x.upper();
  return uniform_in(x, rng);
}

/// Error bound of a long double reference trajectory after `pieces` calls of
/// DubinsCar::flow<long double> (each call: about ten operations correctly rounded and
/// sinl/cosl within an ulp, on values of magnitude at most `magnitude`): 16 units of long double
/// roundoff per call, relative to the magnitude, accumulated over the calls (1.7e-18 per call:
/// 2e-16 m over a hundred pieces at 1 m). An enclosure that drops a term or a rounding by more
/// than that still shows as an escape.
inline long double reference_tolerance(long pieces, long double magnitude) {
  return static_cast<long double>(pieces + 1) * 16.0L *
         std::numeric_limits<long double>::epsilon() * magnitude;
}

/// x, the state after `pieces` reference flow calls, lies in b up to reference_tolerance (with
/// magnitude 1 + |x_i|); pieces < 0: exactly.
template <int N>
bool reference_in_box(const IBox<N>& b, const Eigen::Matrix<long double, N, 1>& x, long pieces) {
  for (int i = 0; i < static_cast<int>(b.size()); ++i) {
    const long double tol = pieces < 0 ? 0.0L : reference_tolerance(pieces, 1.0L + std::fabs(x(i)));
    if (!(b(i).lower() <= x(i) + tol && x(i) - tol <= b(i).upper())) return false;
  }
  return true;
}

}  // namespace vtt::test
