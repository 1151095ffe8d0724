#include "exoservo/core/clock.hpp"

#include <gtest/gtest.h>

#include "exoservo/core/error.hpp"

namespace exoservo::core {
namespace {

TEST(VirtualClock, StartsAtZeroAndAdvancesByWholeTicks) {
  VirtualClock clock(0.0005);
  EXPECT_EQ(clock.now(), 0.0);
  clock.advance();
  EXPECT_DOUBLE_EQ(clock.now(), 0.0005);
  clock.advance(1999);
  EXPECT_EQ(clock.ticks(), 2000);
  EXPECT_DOUBLE_EQ(clock.now(), 1.0);
}

TEST(VirtualClock, HasNoAccumulatedRoundingAfterManyTicks) {
  VirtualClock clock(0.0005);
  double summed = 0.0;
  for (int i = 0; i < 2'000'000; ++i) {
    clock.advance();
    summed += 0.0005;
  }
  // ticks × dt is exact to one rounding; repeated addition drifts. The clock must be the former.
  EXPECT_EQ(clock.now(), 2'000'000 * 0.0005);
  EXPECT_NE(summed, clock.now());
}

TEST(VirtualClock, RejectsNonPositivePeriod) {
  EXPECT_THROW(VirtualClock(0.0), InputError);
  EXPECT_THROW(VirtualClock(-1e-3), InputError);
}

TEST(SteadyClock, IsMonotonicAndSleepsUntilADeadline) {
  SteadyClock clock;
  const double t0 = clock.now();
  clock.sleep_until(t0 + 0.002);
  const double t1 = clock.now();
  EXPECT_GE(t1, t0 + 0.002);
  EXPECT_GE(clock.now(), t1);
}

}  // namespace
}  // namespace exoservo::core
