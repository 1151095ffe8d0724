#include "exoservo/robotlink/robot_client.hpp"

#include <string>

#include "exoservo/core/error.hpp"

namespace exoservo::robotlink {

RobotClient::RobotClient(Channel& channel, Endpoint robot, const core::Clock& clock, ClientConfig config)
    : channel_(channel), robot_(robot), clock_(clock), config_(config) {
  round_trips_.reserve(config_.round_trip_capacity);
}

core::RobotState RobotClient::connect(double timeout_s) {
  const double start = clock_.now();
  std::array<std::uint8_t, kMaxDatagram> buffer{};
  for (;;) {
    send_mode(CommandMode::kHold);
    if (channel_.wait(0.002)) {
      Endpoint from;
      while (const std::size_t n = channel_.receive(buffer.data(), buffer.size(), from)) {
        if (from == robot_ && packet_version(buffer.data(), n) != 0 &&
            packet_version(buffer.data(), n) != kProtocolVersion) {
          throw DriverError("robot " + robot_.to_string() + " speaks protocol version " +
                            std::to_string(packet_version(buffer.data(), n)) + ", this controller version " +
                            std::to_string(kProtocolVersion) + " (docs/protocol.md): nothing was sent but hold");
        }
        bool fresh = false;
        take(buffer.data(), n, from, fresh);
      }
      if (have_state_) {
        last_state_time_ = clock_.now();
        return {last_state_time_, last_.q, last_.dq, last_.tau};
      }
    }
    if (clock_.now() - start > timeout_s) {
      throw DriverError("no state from the robot at udp://" + robot_.to_string() + " within " +
                        std::to_string(timeout_s).substr(0, 4) +
                        " s: is `exoservo robot-server` (or the robot's controller) running there?");
    }
  }
}

bool RobotClient::take(const std::uint8_t* data, std::size_t size, const Endpoint& from, bool& fresh) noexcept {
  if (from != robot_) {
    ++counters_.foreign;
    return false;
  }
  StatePacket p;
  const DecodeError e = decode(data, size, p);
  if (e == DecodeError::kVersion) {
    ++counters_.wrong_version;
    return false;
  }
  if (e != DecodeError::kNone) {
    ++counters_.corrupt;
    return false;
  }
  if (have_state_ && p.sequence == last_.sequence) {
    ++counters_.duplicates;
    return false;
  }
  if (have_state_ && p.sequence < last_.sequence) {
    ++counters_.reordered;
    return false;
  }
  if (fresh) {
    ++counters_.late;  // the one taken before it in this read missed its tick
  }
  if (have_state_) {
    gaps_ += p.sequence - last_.sequence - 1;
  }
  if (p.command_sequence > echoed_ && p.command_sequence + kSendRing > command_sequence_) {
    if (round_trips_.size() < round_trips_.capacity()) {
      round_trips_.push_back(clock_.now() - sent_at_[p.command_sequence % kSendRing]);
    }
  }
  echoed_ = std::max(echoed_, p.command_sequence);
  last_ = p;
  have_state_ = true;
  fresh = true;
  ++counters_.states;
  return true;
}

bool RobotClient::drain() noexcept {
  std::array<std::uint8_t, kMaxDatagram> buffer;
  Endpoint from;
  bool fresh = false;
  while (const std::size_t n = channel_.receive(buffer.data(), buffer.size(), from)) {
    take(buffer.data(), n, from, fresh);
  }
  if (fresh) {
    last_state_time_ = clock_.now();
  }
  return fresh;
}

core::RobotState RobotClient::read() noexcept {
  const bool fresh = drain();
  if (!fresh) {
    ++counters_.stale_ticks;
  }
  const double now = fresh ? last_state_time_ : clock_.now();  // one reading of the clock a tick
  return {now, last_.q, last_.dq, last_.tau, fresh};
}

void RobotClient::send(const CommandPacket& p) noexcept {
  CommandBytes bytes;
  encode(p, bytes);
  sent_at_[p.sequence % kSendRing] = clock_.now();
  ++counters_.commands_sent;
  if (!channel_.send(robot_, bytes.data(), bytes.size())) {
    ++counters_.send_failures;
  }
}

void RobotClient::write(const core::Vector7& tau) noexcept {
  CommandPacket p;
  p.sequence = ++command_sequence_;
  p.state_sequence = last_.sequence;
  p.tau = tau;
  p.mode = braking_ ? CommandMode::kBrake : CommandMode::kTorque;
  send(p);
}

void RobotClient::send_mode(CommandMode mode) noexcept {
  CommandPacket p;
  p.sequence = ++command_sequence_;
  p.state_sequence = last_.sequence;
  p.mode = mode;
  send(p);
}

bool RobotClient::link_lost() const noexcept {
  return have_state_ && clock_.now() - last_state_time_ > config_.state_timeout;
}

const ClientCounters& RobotClient::counters() const noexcept {
  // A reordered state was counted as a gap when the newer one overtook it.
  counters_.lost = gaps_ > counters_.reordered ? gaps_ - counters_.reordered : 0;
  return counters_;
}

}  // namespace exoservo::robotlink
