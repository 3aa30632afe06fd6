#include "core/planning/edge_propagator.hpp"

#include <cmath>

namespace vtt::planning {

Eigen::Vector3d dubins_nominal_flow(const Eigen::Vector3d& x0, Control c, double t) {
  // x(t) = x0 + v t sinc(u t / 2) cos(theta0 + u t / 2): the chord form, regular at u = 0.
  const double half = 0.5 * c.u * t;
  const double sinc = std::fabs(half) < 1e-8 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  const double chord = c.v * t * sinc;
  const double mid_heading = x0(2) + half;
  return {x0(0) + chord * std::cos(mid_heading), x0(1) + chord * std::sin(mid_heading),
          x0(2) + c.u * t};
}

}  // namespace vtt::planning
