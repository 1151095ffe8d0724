#include "exoservo/control/task_clock.hpp"

#include <algorithm>
#include <cmath>

namespace exoservo::control {

void TaskClock::advance(double t, bool paused) noexcept {
  const double dt = std::isnan(last_t_) ? 0.0 : t - last_t_;
  last_t_ = t;
  const double target = paused ? 0.0 : 1.0;
  const double step = pause_ramp_time_ > 0.0 ? dt / pause_ramp_time_ : 1.0;
  const double before = rate_;
  rate_ = target < rate_ ? std::max(target, rate_ - step) : std::min(target, rate_ + step);
  rate_dot_ = dt > 0.0 ? (rate_ - before) / dt : 0.0;
  const double grew = (1.0 - 0.5 * (rate_ + before)) * dt;  // exactly 0 while the rate stays 1
  if (grew != 0.0) {
    lag_ += grew;
    lag_changed_at_ = t;
  }
  history_[static_cast<std::size_t>(ticks_ % kHistory)] = {t, lag_};
  ++ticks_;
}

double TaskClock::lag_at(double t_past) const noexcept {
  if (t_past >= lag_changed_at_) {
    return lag_;
  }
  const std::int64_t oldest = std::max<std::int64_t>(0, ticks_ - kHistory);
  for (std::int64_t k = ticks_ - 1; k >= oldest; --k) {
    const LagSample& s = history_[static_cast<std::size_t>(k % kHistory)];
    if (s.t <= t_past) {
      return s.lag;
    }
  }
  return ticks_ > 0 ? history_[static_cast<std::size_t>(oldest % kHistory)].lag : 0.0;
}

}  // namespace exoservo::control
