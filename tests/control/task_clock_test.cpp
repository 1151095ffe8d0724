// The task's clock against the integral it keeps: lag = ∫ (1 − τ̇) dt, with τ̇ ramping linearly to 0
// over the ramp time when paused and back to 1 on resume.
#include "exoservo/control/task_clock.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace exoservo::control {
namespace {

constexpr double kClockTick = 0.0005;

// A pause of P seconds (longer than both ramps) lags the task by P exactly: the ramp down loses
// ramp/2, the standstill P − ramp, the ramp up ramp/2 (each a trapezoid, which the clock's
// midpoint rule integrates exactly).
TEST(TaskClock, APauseLagsTheTaskByItsLengthAndRampsTheRate) {
  TaskClock clock(0.3);
  double max_rate_step = 0.0;
  double previous_rate = 1.0;
  for (int k = 0; k <= 6000; ++k) {  // 3 s
    const double t = k * kClockTick;
    clock.advance(t, t >= 1.0 && t < 2.0);
    max_rate_step = std::max(max_rate_step, std::abs(clock.rate() - previous_rate));
    previous_rate = clock.rate();
    if (t < 1.0) {
      EXPECT_EQ(clock.lag(), 0.0) << t;  // exactly: no rounding enters while it runs
    }
    if (t > 1.35 && t < 2.0) {
      EXPECT_EQ(clock.rate(), 0.0) << t;
    }
  }
  EXPECT_EQ(clock.rate(), 1.0);
  EXPECT_NEAR(clock.lag(), 1.0, 1e-9);
  EXPECT_NEAR(max_rate_step, kClockTick / 0.3, 1e-12);  // the ramp's slope, per tick
  EXPECT_EQ(clock.ticks(), 6001);
  // A capture maps with the lag of its own tick: after the lag last changed (2.3 s) today's; at
  // 2.2 s, 0.1 s before the ramp up ended, today's less the ramp's last triangle (0.1 s × 1/3 / 2).
  EXPECT_EQ(clock.lag_at(2.9), clock.lag());
  // Within two ticks of the lag's change (1/3 s per s there): the ramp up starts at the tick of
  // 2.0 s itself, and the kept tick is the last at or before 2.2 s.
  EXPECT_NEAR(clock.lag_at(2.2), clock.lag() - 0.1 * (1.0 / 3.0) / 2.0, 2.0 * kClockTick / 3.0);
  // Older than the kept history (2048 ticks): the oldest kept, here still inside the pause.
  EXPECT_GT(clock.lag_at(0.5), 0.0);
  EXPECT_LT(clock.lag_at(0.5), clock.lag());
}

}  // namespace
}  // namespace exoservo::control
