#include "core/tracking/hermite_spline.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace vtt::tracking {
namespace {

TEST(HermiteSpline, InterpolatesEndPointsAndDerivatives) {
  const HermiteSpline s({1.0, 2.0}, {0.5, 0.0}, {2.0, 3.0}, {0.0, 0.4}, 2.5);
  const FlatReference a = s.at(0.0);
  const FlatReference b = s.at(2.5);
  EXPECT_NEAR(a.z[0], 1.0, 1e-12);
  EXPECT_NEAR(a.z[1], 2.0, 1e-12);
  EXPECT_NEAR(a.dz[0], 0.5, 1e-12);
  EXPECT_NEAR(a.dz[1], 0.0, 1e-12);
  EXPECT_NEAR(b.z[0], 2.0, 1e-12);
  EXPECT_NEAR(b.z[1], 3.0, 1e-12);
  EXPECT_NEAR(b.dz[0], 0.0, 1e-12);
  EXPECT_NEAR(b.dz[1], 0.4, 1e-12);
}

TEST(HermiteSpline, DerivativesMatchFiniteDifferences) {
  const HermiteSpline s({0.0, 0.0}, {1.0, 0.2}, {1.0, 1.0}, {0.0, 1.0}, 1.7);
  const double h = 1e-5;
  for (double t = 0.1; t < 1.6; t += 0.1) {
    const FlatReference r = s.at(t);
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(r.dz[k], (s.at(t + h).z[k] - s.at(t - h).z[k]) / (2 * h), 1e-8);
      EXPECT_NEAR(r.ddz[k], (s.at(t + h).dz[k] - s.at(t - h).dz[k]) / (2 * h), 1e-7);
    }
  }
}

TEST(HermiteSpline, ContinuesAlongEndVelocityAfterItsDuration) {
  const HermiteSpline s({0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}, {0.5, 0.5}, 1.0);
  const FlatReference r = s.at(3.0);
  EXPECT_NEAR(r.z[0], 2.0, 1e-12);
  EXPECT_NEAR(r.z[1], 1.0, 1e-12);
  EXPECT_EQ(r.ddz[0], 0.0);
}

TEST(HermiteSpline, EnclosureContainsEverySampledPoint) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int escapes = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double d = 0.1 + 3.0 * unit(rng);
    const HermiteSpline s({u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)},
                          d);
    double a = d * unit(rng);
    double b = d * unit(rng);
    if (a > b) std::swap(a, b);
    const auto box = s.enclose(Interval(a, b));
    for (int i = 0; i <= 100; ++i) {
      const double t = a + (b - a) * i / 100.0;
      const FlatReference r = s.at(t);
      for (int k = 0; k < 2; ++k) escapes += box[k].contains(r.z[k]) ? 0 : 1;
    }
  }
  EXPECT_EQ(escapes, 0);
}

TEST(HermiteSpline, RejectsBadInput) {
  EXPECT_THROW(HermiteSpline({0, 0}, {0, 0}, {1, 1}, {0, 0}, 0.0), std::invalid_argument);
  EXPECT_THROW(HermiteSpline({0, 0}, {0, 0}, {1, 1}, {0, 0}, -1.0), std::invalid_argument);
  EXPECT_THROW(HermiteSpline({0, std::nan("")}, {0, 0}, {1, 1}, {0, 0}, 1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace vtt::tracking
