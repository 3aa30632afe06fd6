#pragma once
/// The actuation disturbance of the simulated plant: applied v = v_cmd (1 + d), applied
/// u = u_cmd + e (DubinsCar's model), with (d, e) held constant until the next switch and then
/// redrawn. Seeded, so a run is reproducible.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string_view>
#include <vector>

#include "core/model/actuation_disturbance.hpp"
#include "core/tube/tube.hpp"

namespace vtt::plant {

/// How (d, e) is chosen at each switch.
enum class DisturbanceMode {
  kNone,         ///< d = e = 0
  kUniform,      ///< uniform in the bounds, every switch period
  kBangBang,     ///< a random corner of the bounds (|d| = dv, |e| = du), every switch period
  kAdversarial,  ///< the corner that maximises the adversary's score after one switch period
  /// The worst case the proof must cover: always at a corner of the bounds, held for a random
  /// time in (0, 2 switch periods], the corner the adversary scores highest over that time (ties,
  /// and no adversary yet: a random corner).
  kWorstCase,
};

/// The parameter spelling: "none", "uniform", "bang_bang", "adversarial", "worst_case".
std::string_view to_string(DisturbanceMode mode);
/// The mode spelt `name` (as to_string), or none.
std::optional<DisturbanceMode> disturbance_mode_named(std::string_view name);

/// (d, e) pair.
struct Disturbance {
  double d = 0.0;
  double e = 0.0;
};

class DisturbanceSource {
 public:
  /// Scores a state (larger = worse for the controller, e.g. minus the distance to the tube's
  /// boundary, or away_from_tube_centre). Must be set for kAdversarial; kWorstCase uses it when
  /// set.
  using Adversary = std::function<double(const Eigen::Vector3d& state)>;

  /// bounds checked (ActuationDisturbance::check; they may exceed the tracker's declared bounds:
  /// negative tests do that); switch_period_s > 0. Throws std::invalid_argument on bad values.
  DisturbanceSource(ActuationDisturbance bounds, DisturbanceMode mode, std::uint64_t seed,
                    double switch_period_s = 0.005);

  void set_adversary(Adversary adversary) { adversary_ = std::move(adversary); }
  bool has_adversary() const noexcept { return static_cast<bool>(adversary_); }

  /// The disturbance for the next hold (switch_period()), for a robot in `state` under the
  /// command (v_cmd, u_cmd). Throws std::logic_error in kAdversarial mode without an adversary.
  Disturbance draw(const Eigen::Vector3d& state, double v_cmd, double u_cmd);

  /// How long the disturbance drawn last is held before the next draw [s] (DubinsPlant reads it
  /// after every draw): the configured period, except in kWorstCase, where every draw picks a
  /// random hold in (0, 2 periods] (the configured period before the first draw).
  double switch_period() const noexcept { return hold_; }
  /// The configured switch period [s].
  double nominal_switch_period() const noexcept { return switch_period_; }
  const ActuationDisturbance& bounds() const noexcept { return bounds_; }
  DisturbanceMode mode() const noexcept { return mode_; }

 private:
  double unit();  // [0, 1)
  double uniform(double lo, double hi);
  Disturbance random_corner();
  /// The corner the adversary scores highest after hold_; ties go to the first corner, or to a
  /// random one of the tied when `random_ties`.
  Disturbance best_corner(const Eigen::Vector3d& state, double v_cmd, double u_cmd,
                          bool random_ties);

  ActuationDisturbance bounds_;
  DisturbanceMode mode_;
  double switch_period_;
  double hold_;
  std::mt19937_64 engine_;
  Adversary adversary_;
};

/// An adversary that pushes the state away from the centre of the tube box it is in: the score
/// of x is its Euclidean distance from the box's centre in units of the box's half-widths
/// (components i < dims: 2 for x, y; 3 for x, y, theta; unbounded ones count 0), for the box
/// containing x whose centre is nearest so measured: 0 at a centre, at most sqrt(dims) inside
/// the tube, 2 + the distance to the nearest centre outside every box (leaving the tube scores
/// highest). The search covers a window of boxes around the one found last, and the whole tube
/// when no box of the window contains x. Throws std::invalid_argument for no boxes or dims not
/// 2 or 3.
DisturbanceSource::Adversary away_from_tube_centre(std::vector<StateBox> boxes, int dims);

}  // namespace vtt::plant
