#include "exoservo/core/clock.hpp"

#include <cmath>
#include <string>
#include <cerrno>
#include <ctime>

#include "exoservo/core/error.hpp"

namespace exoservo::core {

VirtualClock::VirtualClock(double dt) : dt_(dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw InputError("VirtualClock: tick period must be a positive finite number of seconds, got " +
                     std::to_string(dt));
  }
}

SteadyClock::SteadyClock() noexcept : start_(std::chrono::steady_clock::now()) {}

double SteadyClock::now() const noexcept {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

// An absolute deadline on CLOCK_MONOTONIC (libstdc++'s steady_clock): no drift from the time
// spent computing the sleep, unlike a relative one.
void SteadyClock::sleep_until(double t) const noexcept {
  const auto deadline =
      start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(t));
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline.time_since_epoch()).count();
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1000000000);
  ts.tv_nsec = static_cast<long>(ns % 1000000000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace exoservo::core
