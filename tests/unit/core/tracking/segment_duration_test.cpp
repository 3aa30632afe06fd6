// A segment whose duration is only known to lie in an interval (exact nanoseconds as seconds):
// the validator's steps cover up to its upper end and its end box holds the true state at every
// duration inside, from every corner of the start box, against the closed-form flow.
#include <gtest/gtest.h>

#include <array>

#include "core/interval/duration.hpp"
#include "core/model/dubins_car.hpp"
#include "core/tracking/command_validator.hpp"

namespace vtt::tracking {
namespace {

TEST(SegmentDuration, EndBoxHoldsEveryDurationInTheInterval) {
  CommandValidator validator(ValidatorSettings{});
  StateBox start;
  start << Interval(1.0, 1.04), Interval(2.0, 2.04), Interval(0.3, 0.32);
  TubeBox all;
  all.state << Interval(-100, 100), Interval(-100, 100), Interval(-100, 100);
  const std::array<TubeBox, 1> window = {all};
  SegmentCheck check;
  // A wide interval exercises the backward correction; 100 ms of exact ns a realistic one.
  for (const Interval d : {Interval(0.09, 0.1), seconds_of_ns(100'000'001)}) {
    validator.check(start, Segment::command(Interval(0.8), Interval(0.5), d), window, check);
    ASSERT_TRUE(check.ok) << check.reason;
    EXPECT_GE(check.steps.back().time.upper(), d.upper());
    int escapes = 0;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Matrix<long double, 3, 1> x0((corner & 1) ? start(0).upper() : start(0).lower(),
                                                (corner & 2) ? start(1).upper() : start(1).lower(),
                                                (corner & 4) ? start(2).upper() : start(2).lower());
      for (const long double dv : {-0.02L, 0.0L, 0.02L}) {
        for (const long double du : {-0.02L, 0.0L, 0.02L}) {
          for (const long double t :
               {static_cast<long double>(d.lower()), 0.5L * (d.lower() + d.upper()),
                static_cast<long double>(d.upper())}) {
            const auto x = DubinsCar::flow<long double>(x0, 0.8L * (1 + dv), 0.5L + du, t);
            for (int i = 0; i < 3; ++i) {
              escapes += check.end(i).lower() <= x[i] && x[i] <= check.end(i).upper() ? 0 : 1;
            }
          }
        }
      }
    }
    EXPECT_EQ(escapes, 0) << d.lower() << " " << d.upper();
  }
  // The wide interval's end box is the correction, not the whole last step's box.
  validator.check(start, Segment::command(Interval(0.8), Interval(0.5), Interval(0.09, 0.1)),
                  window, check);
  EXPECT_LT(check.end(1).upper() - check.end(1).lower(),
            check.steps.back().box(1).upper() - check.steps.back().box(1).lower());
}

}  // namespace
}  // namespace vtt::tracking
