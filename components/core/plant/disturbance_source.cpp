#include "core/plant/disturbance_source.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/model/dubins_car.hpp"

namespace vtt::plant {

DisturbanceSource::DisturbanceSource(DisturbanceBounds bounds, DisturbanceMode mode,
                                     std::uint64_t seed, double switch_period_s)
    : bounds_(bounds), mode_(mode), switch_period_(switch_period_s), engine_(seed) {
  if (!(bounds.dv >= 0.0) || !(bounds.du >= 0.0) || !std::isfinite(bounds.dv) ||
      !std::isfinite(bounds.du) || !(switch_period_s > 0.0) || !std::isfinite(switch_period_s)) {
    std::ostringstream os;
    os << "DisturbanceSource: need finite dv >= 0, du >= 0, switch period > 0; got dv " << bounds.dv
       << " du " << bounds.du << " period " << switch_period_s;
    throw std::invalid_argument(os.str());
  }
}

double DisturbanceSource::uniform(double lo, double hi) {
  // Own conversion (the standard distributions are implementation-defined): 53 random bits.
  const double u01 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u01;
}

Disturbance DisturbanceSource::draw(const Eigen::Vector3d& state, double v_cmd, double u_cmd) {
  const double dv = bounds_.dv;
  const double du = bounds_.du;
  switch (mode_) {
    case DisturbanceMode::kNone:
      return {};
    case DisturbanceMode::kUniform:
      return {uniform(-dv, dv), uniform(-du, du)};
    case DisturbanceMode::kBangBang:
      return {(engine_() & 1U) != 0 ? dv : -dv, (engine_() & 1U) != 0 ? du : -du};
    case DisturbanceMode::kAdversarial:
      break;
  }
  if (!adversary_) throw std::logic_error("DisturbanceSource: adversarial mode needs an adversary");
  // Greedy worst case: try the four corners over one switching period (the extreme points of
  // the disturbance set), keep the one the adversary likes best. Ties go to the first corner.
  const std::array<Disturbance, 4> corners = {{{dv, du}, {dv, -du}, {-dv, du}, {-dv, -du}}};
  Disturbance best = corners[0];
  double best_score = -std::numeric_limits<double>::infinity();
  for (const Disturbance& c : corners) {
    const Eigen::Vector3d x =
        DubinsCar::flow<double>(state, v_cmd * (1.0 + c.d), u_cmd + c.e, switch_period_);
    const double score = adversary_(x);
    if (score > best_score) {
      best_score = score;
      best = c;
    }
  }
  return best;
}

}  // namespace vtt::plant
