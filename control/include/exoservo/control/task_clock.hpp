// The task's clock: the time the reference runs on, τ = t − lag. It follows the supervisor's pause
// for resistance: its rate ramps to 0 over `pause_ramp_time` (the reference decelerates and stands
// still, and the law holds the arm where it stopped) and back to 1 on resume, so that the reference
// stays smooth; the reference's derivatives scale with the rate (d/dt r(τ(t)) = ṙ(τ) τ̇). It keeps
// the lag of the last kHistory ticks so that a camera sample's capture time maps to task time.
// A value type; real-time safe.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

namespace exoservo::control {

class TaskClock {
 public:
  explicit TaskClock(double pause_ramp_time) noexcept : pause_ramp_time_(pause_ramp_time) {}

  /// Moves to loop time t (ticks need not be evenly spaced: live ones are late, replayed ones the
  /// recording's); `paused`: the supervisor pauses the exercise.
  void advance(double t, bool paused) noexcept;

  /// The lag at this tick: τ = t − lag().
  double lag() const noexcept { return lag_; }
  /// τ̇ (1 running, 0 paused) and its change per second this tick.
  double rate() const noexcept { return rate_; }
  double rate_dot() const noexcept { return rate_dot_; }
  /// The lag at an earlier loop time (a camera sample's capture): this tick's when it has not
  /// changed since; else that of the newest of the last kHistory ticks at or before it, the
  /// oldest kept for an older one.
  double lag_at(double t_past) const noexcept;
  /// Ticks advanced so far.
  std::int64_t ticks() const noexcept { return ticks_; }

  static constexpr std::int64_t kHistory = 2048;  ///< ticks (1.02 s at 2 kHz)

 private:
  struct LagSample {
    double t = 0.0;
    double lag = 0.0;
  };
  double pause_ramp_time_;
  double lag_ = 0.0;
  double rate_ = 1.0;
  double rate_dot_ = 0.0;
  double last_t_ = std::numeric_limits<double>::quiet_NaN();
  double lag_changed_at_ = -std::numeric_limits<double>::infinity();  // the last tick the lag grew
  std::array<LagSample, kHistory> history_{};
  std::int64_t ticks_ = 0;
};

}  // namespace exoservo::control
