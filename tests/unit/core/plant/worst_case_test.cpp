// The worst case the plant simulates by default: the disturbance always at the bounds, switching
// at random times, pushing away from the tube box centre; the pose sensor with the truth exactly
// on a corner of its enclosure. Statistics over fixed seeds, never wall-clock.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <vector>

#include "core/model/dubins_car.hpp"
#include "core/plant/disturbance_source.hpp"
#include "core/plant/dubins_plant.hpp"
#include "core/plant/pose_sensor.hpp"

namespace vtt::plant {
namespace {

constexpr ActuationDisturbance kBounds{0.02, 0.02};
constexpr double kPeriod = 0.005;

/// Boxes every 0.1 m along the x axis, 0.4 m long, 0.6 m wide, heading [-0.5, 0.5]: a straight
/// corridor whose centre line is y = 0, theta = 0.
std::vector<StateBox> corridor() {
  std::vector<StateBox> boxes;
  for (int k = -5; k <= 60; ++k) {
    const double x = 0.1 * k;
    boxes.emplace_back(Interval(x - 0.2, x + 0.2), Interval(-0.3, 0.3), Interval(-0.5, 0.5));
  }
  return boxes;
}

TEST(WorstCaseDisturbance, IsAlwaysAtTheBoundsWithBothSigns) {
  for (const bool with_adversary : {false, true}) {
    DisturbanceSource d(kBounds, DisturbanceMode::kWorstCase, 7, kPeriod);
    if (with_adversary) d.set_adversary(away_from_tube_centre(corridor(), 3));
    Eigen::Vector3d x(0.0, 0.0, 0.0);
    int speeding = 0, turning_left = 0;
    constexpr int kDraws = 2000;
    for (int k = 0; k < kDraws; ++k) {
      const Disturbance w = d.draw(x, 0.5, 0.3 * std::sin(0.01 * k));
      ASSERT_EQ(std::abs(w.d), kBounds.dv) << "draw " << k;
      ASSERT_EQ(std::abs(w.e), kBounds.du) << "draw " << k;
      speeding += w.d > 0;
      turning_left += w.e > 0;
      x = DubinsCar::flow<double>(x, 0.5 * (1 + w.d), 0.3 * std::sin(0.01 * k) + w.e,
                                  d.switch_period());
      if (std::abs(x[1]) > 0.2) x = Eigen::Vector3d(x[0], 0.0, 0.0);  // stay in the corridor
    }
    EXPECT_GT(speeding, 0) << with_adversary;
    EXPECT_LT(speeding, kDraws) << with_adversary;
    EXPECT_GT(turning_left, 0) << with_adversary;
    EXPECT_LT(turning_left, kDraws) << with_adversary;
  }
}

TEST(WorstCaseDisturbance, HoldsForRandomTimesUpToTwoPeriods) {
  DisturbanceSource d(kBounds, DisturbanceMode::kWorstCase, 11, kPeriod);
  EXPECT_EQ(d.switch_period(), kPeriod);  // before the first draw
  std::set<double> holds;
  double sum = 0.0, lo = 1.0, hi = 0.0;
  constexpr int kDraws = 4000;
  for (int k = 0; k < kDraws; ++k) {
    (void)d.draw(Eigen::Vector3d::Zero(), 0.5, 0.0);
    const double h = d.switch_period();
    ASSERT_GT(h, 0.0);
    ASSERT_LE(h, 2 * kPeriod);
    holds.insert(h);
    sum += h;
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  EXPECT_GT(holds.size(), static_cast<std::size_t>(kDraws * 99 / 100));  // all but never equal
  EXPECT_LT(lo, 0.05 * kPeriod);
  EXPECT_GT(hi, 1.95 * kPeriod);
  // Mean T: uniform on (0, 2T] has standard deviation T / sqrt(3); 4000 draws: 0.009 T.
  EXPECT_NEAR(sum / kDraws, kPeriod, 0.05 * kPeriod);
  EXPECT_EQ(d.nominal_switch_period(), kPeriod);
  // The other modes keep the fixed period.
  DisturbanceSource fixed(kBounds, DisturbanceMode::kBangBang, 11, kPeriod);
  (void)fixed.draw(Eigen::Vector3d::Zero(), 0.5, 0.0);
  EXPECT_EQ(fixed.switch_period(), kPeriod);
}

TEST(WorstCaseDisturbance, ThePlantSwitchesAtTheRandomTimes) {
  // No grid points (grid 1e3 s): the observer sees exactly the disturbance switches, and the
  // turn rate between two of them shows the drawn corner.
  DubinsPlant p(Eigen::Vector3d::Zero(),
                DisturbanceSource(kBounds, DisturbanceMode::kWorstCase, 5, kPeriod));
  ASSERT_TRUE(p.submit({1.0, 0.0, 0.0, 10.0}));
  std::vector<double> gaps;
  double t_prev = 0.0;
  Eigen::Vector3d x_prev = p.state();
  p.advance_to(
      2.0,
      [&](double t, const Eigen::Vector3d& x) {
        if (t < 2.0) gaps.push_back(t - t_prev);  // the last piece ends at the target time
        if (t - t_prev > 1e-6) {                  // the heading turns at |e| = du on every piece
          EXPECT_NEAR(std::abs((x[2] - x_prev[2]) / (t - t_prev)), kBounds.du, 1e-6)
              << "at t " << t;
        }
        t_prev = t;
        x_prev = x;
      },
      1e3);
  ASSERT_GT(gaps.size(), 200u);  // mean hold 5 ms over 2 s: about 400
  const auto [lo, hi] = std::minmax_element(gaps.begin(), gaps.end());
  EXPECT_LT(*lo, 0.2 * kPeriod);
  EXPECT_GT(*hi, 1.8 * kPeriod);
  for (const double g : gaps) EXPECT_LE(g, 2 * kPeriod * (1 + 1e-9));
}

/// The centre distance after driving straight along the corridor for 2 s at 0.5 m/s from its
/// centre line, under `mode` (with the corridor's adversary).
double pushed_out(DisturbanceMode mode, std::uint64_t seed) {
  DisturbanceSource d(kBounds, mode, seed, kPeriod);
  const DisturbanceSource::Adversary score = away_from_tube_centre(corridor(), 3);
  d.set_adversary(score);
  DubinsPlant p(Eigen::Vector3d(0.0, 0.0, 0.0), std::move(d));
  EXPECT_TRUE(p.submit({0.5, 0.0, 0.0, 10.0}));
  p.advance_to(2.0);
  return std::abs(p.state()[1]);
}

TEST(WorstCaseDisturbance, PushesAwayFromTheTubeCentreFasterThanUniformOrRandomCorners) {
  // Straight ahead along the corridor's centre line: every lateral metre is the disturbance's.
  // The adversary's heading push at |e| = du for 2 s at 0.5 m/s gives |y| = v du t^2 / 2 = 0.02;
  // uniform and random corners average out to far less.
  double worst_min = 1e300, uniform_max = 0.0, corners_max = 0.0, worst_sum = 0.0;
  constexpr int kSeeds = 20;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const double w = pushed_out(DisturbanceMode::kWorstCase, seed);
    worst_min = std::min(worst_min, w);
    worst_sum += w;
    uniform_max = std::max(uniform_max, pushed_out(DisturbanceMode::kUniform, seed));
    corners_max = std::max(corners_max, pushed_out(DisturbanceMode::kBangBang, seed));
  }
  EXPECT_GT(worst_min, 4.0 * uniform_max);
  EXPECT_GT(worst_min, 4.0 * corners_max);
  EXPECT_GT(worst_sum / kSeeds, 0.015);  // near the 0.02 of a constant outward push
}

TEST(WorstCaseDisturbance, WithoutATubeDrawsRandomCorners) {
  // Before the tube is known nothing can be scored: random corners, as bang-bang.
  DisturbanceSource d(kBounds, DisturbanceMode::kWorstCase, 3, kPeriod);
  EXPECT_FALSE(d.has_adversary());
  EXPECT_NO_THROW((void)d.draw(Eigen::Vector3d::Zero(), 0.5, 0.0));
  DisturbanceSource adversarial(kBounds, DisturbanceMode::kAdversarial, 3, kPeriod);
  EXPECT_THROW((void)adversarial.draw(Eigen::Vector3d::Zero(), 0.5, 0.0), std::logic_error);
}

TEST(TubeCentreAdversary, ScoresTheDistanceFromTheCentreOfTheBoxTheStateIsIn) {
  const std::vector<StateBox> one = {
      StateBox(Interval(0.0, 2.0), Interval(-1.0, 1.0), Interval(-0.5, 0.5))};
  const DisturbanceSource::Adversary a = away_from_tube_centre(one, 3);
  EXPECT_EQ(a(Eigen::Vector3d(1.0, 0.0, 0.0)), 0.0);                      // the centre
  EXPECT_DOUBLE_EQ(a(Eigen::Vector3d(2.0, 0.0, 0.0)), 1.0);               // a face
  EXPECT_DOUBLE_EQ(a(Eigen::Vector3d(1.5, 0.5, 0.25)), std::sqrt(0.75));  // half way, all 3
  EXPECT_GT(a(Eigen::Vector3d(2.5, 0.0, 0.0)), std::sqrt(3.0));           // outside beats inside
  const DisturbanceSource::Adversary planar = away_from_tube_centre(one, 2);
  EXPECT_EQ(planar(Eigen::Vector3d(1.0, 0.0, 3.0)), 0.0);  // heading ignored
  // Far along a long tube: the window misses, the whole tube is searched.
  const DisturbanceSource::Adversary c = away_from_tube_centre(corridor(), 2);
  EXPECT_NEAR(c(Eigen::Vector3d(5.0, 0.15, 0.0)), 0.5, 1e-12);
  EXPECT_NEAR(c(Eigen::Vector3d(0.0, -0.15, 0.0)), 0.5, 1e-12);
  EXPECT_THROW((void)away_from_tube_centre({}, 3), std::invalid_argument);
  EXPECT_THROW((void)away_from_tube_centre(one, 1), std::invalid_argument);
}

TEST(DisturbanceModeNames, RoundTrip) {
  for (const DisturbanceMode m :
       {DisturbanceMode::kNone, DisturbanceMode::kUniform, DisturbanceMode::kBangBang,
        DisturbanceMode::kAdversarial, DisturbanceMode::kWorstCase}) {
    EXPECT_EQ(disturbance_mode_named(to_string(m)), m) << to_string(m);
  }
  EXPECT_EQ(to_string(DisturbanceMode::kWorstCase), "worst_case");
  EXPECT_FALSE(disturbance_mode_named("gaussian").has_value());
  EXPECT_EQ(sensor_mode_named("corner"), SensorMode::kCorner);
  EXPECT_EQ(sensor_mode_named("uniform"), SensorMode::kUniform);
  EXPECT_FALSE(sensor_mode_named("centre").has_value());
}

TEST(CornerSensor, PutsTheTruthExactlyOnACornerInsideTheBox) {
  const SensorBounds h{0.02, 0.03, 0.01};
  PoseSensor sensor(h, 9, SensorMode::kCorner);
  EXPECT_EQ(sensor.mode(), SensorMode::kCorner);
  // Values whose sums round: 0.1 + 0.04 is not a double; huge and tiny magnitudes.
  const std::vector<Eigen::Vector3d> truths = {
      {0.1, 0.2, 0.3}, {1e6 + 0.1, -3.7, -3.14159}, {1e-300, -1e-300, 0.0}, {-0.07, 123.456, 1.57}};
  std::set<int> corners;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d& x = truths[static_cast<std::size_t>(k) % truths.size()];
    const StateBox b = sensor.measure(x);
    int corner = 0;
    for (int i = 0; i < 3; ++i) {
      const double w = 2.0 * (i == 0 ? h.hx : i == 1 ? h.hy : h.htheta);
      ASSERT_LE(b(i).lower(), x[i]);
      ASSERT_LE(x[i], b(i).upper());
      const bool at_lower = b(i).lower() == x[i];
      ASSERT_TRUE(at_lower || b(i).upper() == x[i]) << "component " << i << " of draw " << k;
      ASSERT_GE(b(i).upper() - b(i).lower(), w * (1 - 1e-15));  // the declared width, or more
      ASSERT_LE(b(i).upper() - b(i).lower(), w * (1 + 1e-9) + 1e-300);
      corner |= (at_lower ? 1 : 0) << i;
    }
    corners.insert(corner);
  }
  EXPECT_EQ(corners.size(), 8u);  // every corner of the box occurs
}

TEST(UniformSensor, KeepsTheTruthStrictlyInside) {
  PoseSensor sensor({0.02, 0.02, 0.01}, 9);
  EXPECT_EQ(sensor.mode(), SensorMode::kUniform);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d x(0.1 * k, -0.3, 0.01 * k);
    const StateBox b = sensor.measure(x);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(b(i).lower(), x[i]);
      EXPECT_LT(x[i], b(i).upper());
    }
  }
}

}  // namespace
}  // namespace vtt::plant
