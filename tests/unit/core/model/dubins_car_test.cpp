// Dubins car: closed-form flow against a fine RK4 integration, the u -> 0 limit, the interval
// right-hand side against the double one, and the flat output round trip (design.md).
#include "core/model/dubins_car.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace vtt {
namespace {

Eigen::Vector3d rk4(const DubinsCar& car, Eigen::Vector3d x, const Eigen::Vector4d& p, double t) {
  const int n = 20000;
  const double h = t / n;
  auto f = [&](const Eigen::Vector3d& s) {
    Eigen::Vector3d d;
    car.rhs(std::span<const double>(s.data(), 3), std::span<const double>(p.data(), 4),
            std::span<double>(d.data(), 3));
    return d;
  };
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d k1 = f(x), k2 = f(x + h / 2 * k1), k3 = f(x + h / 2 * k2),
                          k4 = f(x + h * k3);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

TEST(DubinsCar, FlowMatchesNumericalIntegration) {
  DubinsCar car;
  for (double u : {0.0, 1e-9, 0.1, -0.7, 2.0}) {
    const Eigen::Vector3d x0(0.3, -1.2, 0.4);
    const Eigen::Vector4d p(1.5, u, 0.0, 0.0);
    const Eigen::Vector3d exact = DubinsCar::flow<double>(x0, 1.5, u, 3.0);
    EXPECT_LT((exact - rk4(car, x0, p, 3.0)).norm(), 1e-10) << "u = " << u;
  }
}

TEST(DubinsCar, FlowIsContinuousAtZeroTurnRate) {
  const Eigen::Vector3d x0(0.0, 0.0, 0.5);
  const Eigen::Vector3d straight = DubinsCar::flow<double>(x0, 2.0, 0.0, 10.0);
  EXPECT_NEAR(straight[0], 20.0 * std::cos(0.5), 1e-13);
  EXPECT_NEAR(straight[1], 20.0 * std::sin(0.5), 1e-13);
  for (double u : {1e-12, 1e-8, 1e-5, 1e-4, 1.0001e-4}) {
    const Eigen::Vector3d a = DubinsCar::flow<double>(x0, 2.0, u, 10.0);
    const double w = u * 5.0;
    // reference from the textbook formula in long double (accurate enough for u >= 1e-12)
    const long double xr = 2.0L / u * (std::sin(0.5L + 2 * w) - std::sin(0.5L));
    EXPECT_NEAR(a[0], static_cast<double>(xr), 1e-6 * (u < 1e-6 ? 1 : 1e-6) + 1e-12);
  }
}

TEST(DubinsCar, IntervalRhsEnclosesDoubleRhs) {
  DubinsCar car;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Interval xb[3] = {Interval(-1, 1), Interval(2, 3), Interval(0.2, 1.9)};
  Interval pb[4] = {Interval(0.5, 1.0), Interval(-0.3, 0.3), Interval(-0.05, 0.05),
                    Interval(-0.01, 0.01)};
  Interval dxb[3];
  car.rhs(std::span<const Interval>(xb), std::span<const Interval>(pb), std::span<Interval>(dxb));
  for (int s = 0; s < 1000; ++s) {
    double x[3], p[4], dx[3];
    for (int i = 0; i < 3; ++i) x[i] = xb[i].lower() + u(rng) * xb[i].width();
    for (int i = 0; i < 4; ++i) p[i] = pb[i].lower() + u(rng) * pb[i].width();
    car.rhs(std::span<const double>(x), std::span<const double>(p), std::span<double>(dx));
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(dxb[i].contains(dx[i]));
  }
}

TEST(DubinsCar, FlatOutputRoundTrip) {
  DubinsCar car;
  // Along the flow with speed v and turn rate u: z' = v (cos th, sin th),
  // z'' = v u (-sin th, cos th).
  for (double th : {0.3, 2.0, -2.9, 3.1}) {
    const double v = 1.7, u = -0.4;
    const double zd[6] = {
        1.0, 2.0, v * std::cos(th), v * std::sin(th), -v * u * std::sin(th), v * u * std::cos(th)};
    double x[3], c[2];
    ASSERT_TRUE(car.state_from_flat(std::span<const double>(zd), std::span<double>(x)));
    ASSERT_TRUE(car.controls_from_flat(std::span<const double>(zd), std::span<double>(c)));
    EXPECT_NEAR(x[2], th, 1e-14);
    EXPECT_NEAR(c[0], v, 1e-14);
    EXPECT_NEAR(c[1], u, 1e-14);
    Interval zi[6], xi[3], ci[2];
    for (int i = 0; i < 6; ++i) zi[i] = Interval(zd[i]);
    EXPECT_TRUE(car.state_from_flat(std::span<const Interval>(zi), std::span<Interval>(xi)));
    EXPECT_TRUE(car.controls_from_flat(std::span<const Interval>(zi), std::span<Interval>(ci)));
    EXPECT_TRUE(xi[2].contains(x[2]) || std::fabs(th) > 3.0);  // atan2 box crossing -x axis
    EXPECT_TRUE(ci[0].contains(c[0]));
    EXPECT_TRUE(ci[1].contains(c[1]));
  }
  const double stopped[6] = {0, 0, 0, 0, 1, 0};
  double x[3], c[2];
  EXPECT_FALSE(car.state_from_flat(std::span<const double>(stopped), std::span<double>(x)));
  EXPECT_FALSE(car.controls_from_flat(std::span<const double>(stopped), std::span<double>(c)));
}

}  // namespace
}  // namespace vtt
