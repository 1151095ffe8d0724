#include "exoservo/robotlink/robot_endpoint.hpp"

namespace exoservo::robotlink {

RobotEndpoint::RobotEndpoint(Channel& channel, EndpointConfig config) : channel_(channel), config_(config) {}

void RobotEndpoint::take(const std::uint8_t* data, std::size_t size, const Endpoint& from, double t) noexcept {
  const bool owner_silent = !has_peer_ || t - last_command_t_ > config_.release;
  if (has_peer_ && from != peer_ && !owner_silent) {
    ++counters_.foreign;
    return;
  }
  CommandPacket p;
  const DecodeError e = decode(data, size, p);
  if (e == DecodeError::kVersion) {
    ++counters_.wrong_version;
    return;
  }
  if (e != DecodeError::kNone) {
    if (e == DecodeError::kNonFinite) faults_ |= fault::kNonFinite;
    ++counters_.corrupt;
    return;
  }
  if (!has_peer_ || from != peer_) {  // a new controller takes the robot: its own sequence, and
    has_peer_ = true;                  // it must arm the robot itself
    peer_ = from;
    last_command_sequence_ = 0;
    armed_ = false;
    command_ = {CommandMode::kBrake, core::Vector7::Zero()};  // nothing of the last owner's goes on
  } else if (p.sequence <= last_command_sequence_) {
    ++counters_.out_of_order;
    return;
  }
  last_command_sequence_ = p.sequence;
  last_command_t_ = t;
  ++counters_.commands;
  switch (p.mode) {
    case CommandMode::kHold:
      armed_ = true;
      faults_ = 0;
      command_ = {CommandMode::kHold, core::Vector7::Zero()};
      break;
    case CommandMode::kBrake:  // disarms: torque again only after a new hold
      command_ = {CommandMode::kBrake, core::Vector7::Zero()};
      armed_ = false;
      break;
    case CommandMode::kTorque:
      if (armed_) {
        command_ = {CommandMode::kTorque, p.tau};
      } else {
        ++counters_.unarmed;
      }
      break;
  }
}

RobotCommand RobotEndpoint::poll(double t) noexcept {
  std::array<std::uint8_t, kMaxDatagram> buffer;
  Endpoint from;
  while (const std::size_t n = channel_.receive(buffer.data(), buffer.size(), from)) {
    take(buffer.data(), n, from, t);
  }
  // The watchdog: a robot told to move or hold stops when its controller falls silent.
  if (command_.mode != CommandMode::kBrake && has_peer_ && t - last_command_t_ > config_.watchdog) {
    command_ = {CommandMode::kBrake, core::Vector7::Zero()};
    armed_ = false;
    faults_ |= fault::kWatchdog;
    ++counters_.watchdog_brakes;
    if (brakes_recorded_ < kMaxBrakes) {
      brakes_[brakes_recorded_++] = {t, t - last_command_t_};
    }
  }
  return command_;
}

void RobotEndpoint::publish(double t, const core::Vector7& q, const core::Vector7& dq,
                            const core::Vector7& tau) noexcept {
  if (!has_peer_) {
    return;
  }
  StatePacket p;
  p.sequence = ++state_sequence_;
  p.command_sequence = last_command_sequence_;
  p.robot_time = t;
  p.q = q;
  p.dq = dq;
  p.tau = tau;
  p.status = command_.mode == CommandMode::kTorque ? status::kTorque
             : command_.mode == CommandMode::kHold ? status::kHolding
                                                   : status::kBraked;
  p.faults = faults_;
  StateBytes bytes;
  encode(p, bytes);
  ++counters_.states_sent;
  if (!channel_.send(peer_, bytes.data(), bytes.size())) {
    ++counters_.send_failures;
  }
}

}  // namespace exoservo::robotlink
