#include "exoservo/core/clock.hpp"

#include <cmath>
#include <string>
#include <thread>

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

void SteadyClock::sleep_until(double t) const {
  const auto deadline =
      start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(t));
  std::this_thread::sleep_until(deadline);
}

}  // namespace exoservo::core
