// The controller's side of the driver protocol: a core::RobotDriver that talks to a robot over
// a Channel. Each read() takes every state packet waiting, keeps the newest valid one from the
// robot's address and counts what it refused or skipped; each write() answers it with a torque
// command. Real-time safe after connect().
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "exoservo/core/robot_driver.hpp"
#include "exoservo/core/clock.hpp"
#include "exoservo/robotlink/channel.hpp"
#include "exoservo/robotlink/protocol.hpp"

namespace exoservo::robotlink {

/// What the link saw, for metrics.json's `link` section (docs/protocol.md).
struct ClientCounters {
  std::uint64_t states = 0;         ///< valid states taken (each newer than the one before)
  /// Sequence numbers never received: the gaps, less the states that came late to fill them (an
  /// old duplicate arriving after a newer state counts as reordered too, so this can undercount).
  std::uint64_t lost = 0;
  std::uint64_t duplicates = 0;     ///< a sequence number received again
  std::uint64_t reordered = 0;      ///< older than a state already taken (arrived after a newer one)
  std::uint64_t late = 0;           ///< superseded in the same read by a newer one: it missed its tick
  std::uint64_t corrupt = 0;        ///< wrong size, magic, type, CRC, or NaN/inf in a value
  std::uint64_t wrong_version = 0;  ///< another protocol version
  std::uint64_t foreign = 0;        ///< from an address other than the robot's: dropped
  std::uint64_t stale_ticks = 0;    ///< ticks whose read() found no new state (the last one was reused)
  std::uint64_t commands_sent = 0;
  std::uint64_t send_failures = 0;
};

struct ClientConfig {
  /// No new state for this long (s) and the link counts as lost: the session stops.
  double state_timeout = 0.010;
  /// Round-trip samples kept (the rest are not), allocated at construction.
  std::size_t round_trip_capacity = 1 << 20;
};

class RobotClient final : public core::RobotDriver {
 public:
  /// `clock`: the controller's; RobotState::t is this clock's time of the read.
  RobotClient(Channel& channel, Endpoint robot, const core::Clock& clock, ClientConfig config = {});

  /// Before any torque: sends hold commands (which also re-arm a robot braked by its watchdog)
  /// until a valid state arrives, and returns it. Throws DriverError when none arrives within
  /// `timeout_s`, or the robot answers in another protocol version. Not real-time.
  core::RobotState connect(double timeout_s);

  /// The tick's read: take() every waiting state; a tick that found none counts as stale.
  core::RobotState read() noexcept override;
  /// Takes every waiting state, outside the loop's ticks (keeping the link fresh before the first
  /// one): not a tick, so never a stale one. True when a new state arrived.
  bool drain() noexcept;
  /// A torque command answering the newest state.
  /// A torque command, or once engage_brakes() was called a brake command.
  void write(const core::Vector7& tau) noexcept override;
  void engage_brakes() noexcept override { braking_ = true; }
  /// A hold or brake command (no torque).
  void send_mode(CommandMode mode) noexcept;

  /// True when no new state has arrived for config.state_timeout.
  bool link_lost() const noexcept;
  /// False when the link is lost or the robot reports that its watchdog braked it.
  bool link_ok() const noexcept override { return !link_lost() && (last_.faults & fault::kWatchdog) == 0; }
  const StatePacket& last_state() const noexcept { return last_; }
  const ClientCounters& counters() const noexcept;
  /// Time from sending a command to reading the first state that says the robot had it, s.
  const std::vector<double>& round_trips() const noexcept { return round_trips_; }
  Endpoint robot() const noexcept { return robot_; }

 private:
  void send(const CommandPacket& p) noexcept;
  bool take(const std::uint8_t* data, std::size_t size, const Endpoint& from, bool& fresh) noexcept;

  Channel& channel_;
  Endpoint robot_;
  const core::Clock& clock_;
  ClientConfig config_;
  StatePacket last_;
  bool have_state_ = false;
  double last_state_time_ = 0.0;
  std::uint64_t command_sequence_ = 0;
  bool braking_ = false;
  std::uint64_t gaps_ = 0;
  std::uint64_t echoed_ = 0;  // the newest command sequence the robot has echoed
  static constexpr std::size_t kSendRing = 256;
  std::array<double, kSendRing> sent_at_{};
  std::vector<double> round_trips_;
  mutable ClientCounters counters_;
};

}  // namespace exoservo::robotlink
