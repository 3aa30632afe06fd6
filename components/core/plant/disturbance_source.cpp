#include "core/plant/disturbance_source.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/model/dubins_car.hpp"

namespace vtt::plant {

namespace {

constexpr std::array<std::pair<DisturbanceMode, std::string_view>, 5> kModeNames = {{
    {DisturbanceMode::kNone, "none"},
    {DisturbanceMode::kUniform, "uniform"},
    {DisturbanceMode::kBangBang, "bang_bang"},
    {DisturbanceMode::kAdversarial, "adversarial"},
    {DisturbanceMode::kWorstCase, "worst_case"},
}};

}  // namespace

std::string_view to_string(DisturbanceMode mode) {
  for (const auto& [m, name] : kModeNames) {
    if (m == mode) return name;
  }
  return "unknown";
}

std::optional<DisturbanceMode> disturbance_mode_named(std::string_view name) {
  for (const auto& [m, n] : kModeNames) {
    if (n == name) return m;
  }
  return std::nullopt;
}

DisturbanceSource::DisturbanceSource(ActuationDisturbance bounds, DisturbanceMode mode,
                                     std::uint64_t seed, double switch_period_s)
    : bounds_(bounds),
      mode_(mode),
      switch_period_(switch_period_s),
      hold_(switch_period_s),
      engine_(seed) {
  bounds.check("DisturbanceSource");
  if (!(switch_period_s > 0.0) || !std::isfinite(switch_period_s)) {
    throw std::invalid_argument("DisturbanceSource: need a finite switch period > 0, got " +
                                std::to_string(switch_period_s));
  }
}

double DisturbanceSource::unit() {
  // Own conversion (the standard distributions are implementation-defined): 53 random bits.
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double DisturbanceSource::uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

Disturbance DisturbanceSource::random_corner() {
  return {(engine_() & 1U) != 0 ? bounds_.dv : -bounds_.dv,
          (engine_() & 1U) != 0 ? bounds_.du : -bounds_.du};
}

Disturbance DisturbanceSource::draw(const Eigen::Vector3d& state, double v_cmd, double u_cmd) {
  // (0, 2 T]: 1 - unit() is in (0, 1]; the mean hold is T, as in the other modes.
  hold_ =
      mode_ == DisturbanceMode::kWorstCase ? 2.0 * switch_period_ * (1.0 - unit()) : switch_period_;
  switch (mode_) {
    case DisturbanceMode::kNone:
      return {};
    case DisturbanceMode::kUniform:
      return {uniform(-bounds_.dv, bounds_.dv), uniform(-bounds_.du, bounds_.du)};
    case DisturbanceMode::kBangBang:
      return random_corner();
    case DisturbanceMode::kAdversarial:
      if (!adversary_) {
        throw std::logic_error("DisturbanceSource: adversarial mode needs an adversary");
      }
      return best_corner(state, v_cmd, u_cmd, false);
    case DisturbanceMode::kWorstCase:
      return adversary_ ? best_corner(state, v_cmd, u_cmd, true) : random_corner();
  }
  return {};
}

Disturbance DisturbanceSource::best_corner(const Eigen::Vector3d& state, double v_cmd, double u_cmd,
                                           bool random_ties) {
  // Greedy worst case: try the four corners over the hold (the extreme points of the
  // disturbance set), keep the one the adversary likes best.
  const double dv = bounds_.dv;
  const double du = bounds_.du;
  const std::array<Disturbance, 4> corners = {{{dv, du}, {dv, -du}, {-dv, du}, {-dv, -du}}};
  Disturbance best = corners[0];
  double best_score = -std::numeric_limits<double>::infinity();
  std::uint64_t ties = 0;
  for (const Disturbance& c : corners) {
    const Eigen::Vector3d x =
        DubinsCar::flow<double>(state, v_cmd * (1.0 + c.d), u_cmd + c.e, hold_);
    const double score = adversary_(x);
    if (score > best_score) {
      best_score = score;
      best = c;
      ties = 1;
    } else if (random_ties && score == best_score && engine_() % ++ties == 0) {
      best = c;  // each of the tied corners is kept with probability 1 / ties
    }
  }
  return best;
}

namespace {

/// Outside every box the score is this plus the distance to the nearest centre: above any
/// score inside (at most sqrt(3)).
constexpr double kOutside = 2.0;

/// x relative to b: inside b (every bounded component), and the Euclidean distance from b's
/// centre in units of b's half-widths (unbounded components count 0).
struct CentreDistance {
  bool inside = true;
  double distance = 0.0;
};

CentreDistance centre_distance(const StateBox& b, const Eigen::Vector3d& x, int dims) {
  CentreDistance r;
  double sum = 0.0;
  for (int i = 0; i < dims; ++i) {
    const double lo = b(i).lower();
    const double hi = b(i).upper();
    r.inside = r.inside && lo <= x[i] && x[i] <= hi;
    if (!std::isfinite(lo) || !std::isfinite(hi)) continue;  // no face to push towards
    const double h = 0.5 * (hi - lo);
    const double off = x[i] - (0.5 * lo + 0.5 * hi);
    const double q = h > 0.0 ? off / h : (off != 0.0 ? kOutside : 0.0);
    sum += q * q;
  }
  r.distance = std::sqrt(sum);
  return r;
}

struct CentreSearch {
  std::vector<StateBox> boxes;
  int dims = 3;
  std::size_t hint = 0;  // the box found last

  /// The score over boxes [lo, hi]; false if none of them contains x.
  bool score(std::size_t lo, std::size_t hi, const Eigen::Vector3d& x, double& out) {
    double in = std::numeric_limits<double>::infinity();
    double any = in;
    std::size_t at = hint;
    for (std::size_t k = lo; k <= hi; ++k) {
      const CentreDistance c = centre_distance(boxes[k], x, dims);
      if (c.inside && c.distance < in) {
        in = c.distance;
        at = k;
      }
      any = std::min(any, c.distance);
    }
    const bool found = std::isfinite(in);
    out = found ? in : kOutside + any;
    if (found) hint = at;
    return found;
  }
};

}  // namespace

DisturbanceSource::Adversary away_from_tube_centre(std::vector<StateBox> boxes, int dims) {
  if (boxes.empty() || (dims != 2 && dims != 3)) {
    std::ostringstream os;
    os << "away_from_tube_centre: need boxes and dims 2 or 3, got " << boxes.size()
       << " boxes, dims " << dims;
    throw std::invalid_argument(os.str());
  }
  constexpr std::size_t kWindow = 24;
  auto s = std::make_shared<CentreSearch>(CentreSearch{std::move(boxes), dims});
  return [s](const Eigen::Vector3d& x) {
    const std::size_t last = s->boxes.size() - 1;
    const std::size_t h = s->hint;
    double score = 0.0;
    if (!s->score(h > kWindow ? h - kWindow : 0, std::min(h + kWindow, last), x, score)) {
      (void)s->score(0, last, x, score);  // in no box of the window: the whole tube
    }
    return score;
  };
}

}  // namespace vtt::plant
