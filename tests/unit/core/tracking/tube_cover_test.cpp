#include "core/tracking/tube_cover.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/tracking/tube_locator.hpp"

namespace vtt::tracking {
namespace {

TubeBox make_box(double x0, double x1, double y0, double y1, double th0 = -1.0, double th1 = 1.0) {
  TubeBox b;
  b.time = Interval(0.0, 1.0);
  b.state << Interval(x0, x1), Interval(y0, y1), Interval(th0, th1);
  b.flat = entire_box<4>();
  return b;
}

StateBox state(double x0, double x1, double y0, double y1, double th0 = 0.0, double th1 = 0.0) {
  StateBox s;
  s << Interval(x0, x1), Interval(y0, y1), Interval(th0, th1);
  return s;
}

TEST(TubeCover, InsideOneBoxAndStraddlingTwo) {
  const std::vector<TubeBox> tube = {make_box(0, 1, 0, 1), make_box(0.8, 2, 0.2, 0.9)};
  const CoverSettings s;
  EXPECT_TRUE(covered_by(state(0.1, 0.2, 0.1, 0.2), tube, s));
  // Straddles the face x = 1 inside the second box's y range: covered by the union only.
  EXPECT_TRUE(covered_by(state(0.7, 1.3, 0.3, 0.6), tube, s));
  // Sticks out below the second box beyond x = 1.
  EXPECT_FALSE(covered_by(state(0.7, 1.3, 0.1, 0.6), tube, s));
  // Heading outside every box: only a position check passes.
  EXPECT_FALSE(covered_by(state(0.1, 0.2, 0.1, 0.2, 1.5, 1.6), tube, s));
  EXPECT_TRUE(covered_by(state(0.1, 0.2, 0.1, 0.2, 1.5, 1.6), tube,
                         CoverSettings{CoverDims::kPosition, 64}));
  EXPECT_FALSE(covered_by(StateBox::Constant(Interval::empty()), tube, s));
}

TEST(TubeCover, NeverClaimsAPointOutsideTheUnion) {
  // Soundness against sampling: whenever covered_by says yes, every sample of the box lies in
  // some tube box. Random L-shaped and staircase unions with random query boxes.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int yes = 0, escapes = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<TubeBox> tube;
    double x = 0.0, y = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double w = 0.3 + 0.4 * u(rng), h = 0.3 + 0.4 * u(rng);
      tube.push_back(make_box(x, x + w, y, y + h, -0.5 * u(rng), 0.5 * u(rng)));
      x += w * (0.3 + 0.6 * u(rng));
      y += h * (0.6 * u(rng) - 0.2);
    }
    const double qx = 1.5 * u(rng), qy = 1.0 * u(rng) - 0.2;
    const StateBox q =
        state(qx, qx + 0.4 * u(rng), qy, qy + 0.4 * u(rng), -0.2 * u(rng), 0.2 * u(rng));
    if (!covered_by(q, tube, CoverSettings{})) continue;
    ++yes;
    for (int s = 0; s < 200; ++s) {
      Eigen::Vector3d p;
      for (int i = 0; i < 3; ++i) p[i] = q(i).lower() + u(rng) * (q(i).upper() - q(i).lower());
      bool in = false;
      for (const TubeBox& t : tube) in = in || contains(t.state, p);
      escapes += in ? 0 : 1;
    }
  }
  EXPECT_GT(yes, 100);  // the test exercises the positive answers
  EXPECT_EQ(escapes, 0);
}

TEST(TubeLocator, FindsTheFurthestContainingBoxInItsWindow) {
  Tube tube;
  for (int k = 0; k < 40; ++k) tube.boxes.push_back(make_box(0.1 * k, 0.1 * k + 0.5, 0, 1));
  TubeLocator loc(LocatorSettings{4, CoverDims::kPose});
  // (0.45, 0.5) lies in boxes 0..4: the window [0, 4] gives 4.
  EXPECT_EQ(loc.locate(tube, state(0.45, 0.5, 0.5, 0.6)), 4U);
  // Far ahead of the window: not found, index kept.
  EXPECT_FALSE(loc.locate(tube, state(3.0, 3.1, 0.5, 0.6)).has_value());
  EXPECT_EQ(loc.current(), 4U);
  // Moves forward within the window: (0.85, 0.9) is in boxes 4..8.
  EXPECT_EQ(loc.locate(tube, state(0.85, 0.9, 0.5, 0.6)), 8U);
  // Outside every box, but the midpoint is in one: the midpoint rule applies.
  EXPECT_EQ(loc.locate(tube, state(0.85, 0.9, 0.9, 1.05)), 8U);
  EXPECT_FALSE(loc.locate(tube, state(0.85, 0.9, 1.1, 1.2)).has_value());
}

}  // namespace
}  // namespace vtt::tracking
