// Time for the control loop. The tick body is shared by `sim` (virtual clock, as fast as possible)
// and `run` (steady clock, 2 kHz); only the clock differs (DESIGN.md, Data flow).
#pragma once

#include <chrono>
#include <cstdint>

namespace exoservo::core {

/// A source of time in seconds. now() is real-time safe.
class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now() const noexcept = 0;
};

/// Deterministic time stepped by the simulation: now() = ticks × dt exactly, with no accumulated
/// rounding, so the same run gives bit-identical time stamps.
class VirtualClock final : public Clock {
 public:
  /// dt: tick period in seconds, > 0 (throws InputError otherwise).
  explicit VirtualClock(double dt);
  double now() const noexcept override { return static_cast<double>(ticks_) * dt_; }
  void advance(std::int64_t ticks = 1) noexcept { ticks_ += ticks; }
  std::int64_t ticks() const noexcept { return ticks_; }
  double dt() const noexcept { return dt_; }

 private:
  double dt_;
  std::int64_t ticks_ = 0;
};

/// Wall-clock time from std::chrono::steady_clock, zero at construction.
class SteadyClock final : public Clock {
 public:
  SteadyClock() noexcept;
  double now() const noexcept override;
  /// Sleeps until now() ≥ t (returns at once when t is already past).
  void sleep_until(double t) const noexcept;

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace exoservo::core
