// The robot's side of the driver protocol, as the exoskeleton's real-time controller runs it (and
// `exoservo robot-server` does): takes the controller's commands, decides what the robot does
// (torque, hold, brake), runs the communication watchdog, and publishes the state. It holds no
// plant and no clock: the caller passes the robot's time. Real-time safe.
//
// One controller at a time: the first address to send a valid command owns the robot; commands
// from any other address are dropped and counted until the owner has been silent for
// `release` s. The robot starts braked and takes torque only after a hold command from its
// current owner has armed it; a brake (commanded or the watchdog's) and a change of owner disarm
// it again (a watchdog fault bit stays set until the next hold).
#pragma once

#include <array>
#include <cstdint>

#include "exoservo/core/types.hpp"
#include "exoservo/robotlink/channel.hpp"
#include "exoservo/robotlink/protocol.hpp"

namespace exoservo::robotlink {

struct EndpointConfig {
  double watchdog = 0.010;  ///< s without a valid command → brake (20 ticks at 2 kHz)
  double release = 1.0;     ///< s of silence after which another controller may take the robot
};

struct EndpointCounters {
  std::uint64_t commands = 0;       ///< valid commands taken
  std::uint64_t corrupt = 0;        ///< wrong size, magic, type, CRC, mode, NaN/inf
  std::uint64_t wrong_version = 0;
  std::uint64_t foreign = 0;        ///< from an address other than the controller's
  std::uint64_t out_of_order = 0;   ///< a command sequence not newer than the last taken
  std::uint64_t unarmed = 0;        ///< torque commands refused before a hold armed the robot
  std::uint64_t watchdog_brakes = 0;
  std::uint64_t states_sent = 0;
  std::uint64_t send_failures = 0;
};

/// What the robot is to do this tick.
struct RobotCommand {
  CommandMode mode = CommandMode::kBrake;
  core::Vector7 tau = core::Vector7::Zero();  ///< kTorque only
};

/// A brake by the watchdog: when, and how long the controller had been silent.
struct WatchdogBrake {
  double t = 0.0;
  double silent_for = 0.0;
};

class RobotEndpoint {
 public:
  RobotEndpoint(Channel& channel, EndpointConfig config = {});

  /// Takes every waiting command at robot time t and returns what the robot does now.
  RobotCommand poll(double t) noexcept;
  /// Sends the state sampled at robot time t to the controller (if there is one).
  void publish(double t, const core::Vector7& q, const core::Vector7& dq, const core::Vector7& tau) noexcept;

  bool has_controller() const noexcept { return has_peer_; }
  Endpoint controller() const noexcept { return peer_; }
  CommandMode mode() const noexcept { return command_.mode; }
  std::uint32_t faults() const noexcept { return faults_; }
  const EndpointCounters& counters() const noexcept { return counters_; }
  static constexpr std::size_t kMaxBrakes = 64;
  std::size_t brake_count() const noexcept { return brakes_recorded_; }
  const WatchdogBrake& brake(std::size_t i) const noexcept { return brakes_[i]; }
  /// The time of the last valid command (−1: none yet).
  double last_command_time() const noexcept { return last_command_t_; }

 private:
  void take(const std::uint8_t* data, std::size_t size, const Endpoint& from, double t) noexcept;

  Channel& channel_;
  EndpointConfig config_;
  EndpointCounters counters_;
  RobotCommand command_;
  bool armed_ = false;
  bool has_peer_ = false;
  Endpoint peer_;
  double last_command_t_ = -1.0;
  std::uint64_t last_command_sequence_ = 0;
  std::uint64_t state_sequence_ = 0;
  std::uint32_t faults_ = 0;
  std::array<WatchdogBrake, kMaxBrakes> brakes_{};
  std::size_t brakes_recorded_ = 0;
};

}  // namespace exoservo::robotlink
