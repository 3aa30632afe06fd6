#include "core/model/actuation_disturbance.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vtt {

void ActuationDisturbance::check(std::string_view user) const {
  if (dv >= 0.0 && du >= 0.0 && std::isfinite(dv) && std::isfinite(du)) return;
  std::ostringstream os;
  os << user << ": disturbance bounds must be finite and >= 0, got dv " << dv << " du " << du;
  throw std::invalid_argument(os.str());
}

}  // namespace vtt
