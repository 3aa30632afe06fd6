#include "core/model/dubins_car.hpp"

#include <stdexcept>
#include <string>

namespace vtt {

Eigen::Matrix<Interval, DubinsCar::kParamDim, 1> DubinsCar::parameter_box(const Interval& v_cmd,
                                                                          const Interval& u_cmd,
                                                                          double dv, double du) {
  if (!(dv >= 0.0) || !(du >= 0.0) || !std::isfinite(dv) || !std::isfinite(du)) {
    throw std::invalid_argument(
        "DubinsCar::parameter_box: disturbance bounds must be finite and "
        ">= 0 (dv = " +
        std::to_string(dv) + ", du = " + std::to_string(du) + ")");
  }
  Eigen::Matrix<Interval, kParamDim, 1> p;
  p[kSpeed] = v_cmd;
  p[kTurnRate] = u_cmd;
  p[kSpeedDisturbance] = Interval(-dv, dv);
  p[kTurnDisturbance] = Interval(-du, du);
  return p;
}

void DubinsCar::flat_output(std::span<const double> x, std::span<double> z) const {
  z[0] = x[kX];
  z[1] = x[kY];
}

void DubinsCar::flat_output(std::span<const Interval> x, std::span<Interval> z) const {
  z[0] = x[kX];
  z[1] = x[kY];
}

bool DubinsCar::state_from_flat(std::span<const double> zd, std::span<double> x) const {
  x[kX] = zd[0];
  x[kY] = zd[1];
  if (zd[2] == 0.0 && zd[3] == 0.0) return false;
  x[kTheta] = std::atan2(zd[3], zd[2]);
  return true;
}

bool DubinsCar::state_from_flat(std::span<const Interval> zd, std::span<Interval> x) const {
  x[kX] = zd[0];
  x[kY] = zd[1];
  x[kTheta] = atan2(zd[3], zd[2]);
  return !(zd[2].contains(0.0) && zd[3].contains(0.0));
}

bool DubinsCar::controls_from_flat(std::span<const double> zd, std::span<double> u) const {
  const double speed2 = zd[2] * zd[2] + zd[3] * zd[3];
  if (!(speed2 > 0.0)) return false;
  u[0] = std::sqrt(speed2);
  u[1] = (zd[2] * zd[5] - zd[3] * zd[4]) / speed2;
  return true;
}

bool DubinsCar::controls_from_flat(std::span<const Interval> zd, std::span<Interval> u) const {
  const Interval speed2 = sqr(zd[2]) + sqr(zd[3]);
  u[0] = sqrt(speed2);
  u[1] = (zd[2] * zd[5] - zd[3] * zd[4]) / speed2;
  return speed2.lower() > 0.0;
}

}  // namespace vtt
