// The driver protocol between the controller (`exoservo run`) and the exoskeleton's real-time
// controller (or `exoservo robot-server`), docs/protocol.md. Per tick the robot sends one state
// packet and the controller answers with one command packet. Fixed-size little-endian datagrams,
// each ending in a CRC-32 of everything before it. Encoding and decoding are real-time safe.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "exoservo/core/types.hpp"

namespace exoservo::robotlink {

inline constexpr std::uint32_t kPacketMagic = 0x534F5845;  ///< "EXOS" as the first four bytes on the wire
inline constexpr std::uint16_t kProtocolVersion = 1;

enum class PacketType : std::uint16_t { kState = 1, kCommand = 2 };

/// What the controller asks the robot to do with this command.
enum class CommandMode : std::uint8_t {
  kTorque = 1,  ///< apply tau
  kHold = 2,    ///< the robot holds its posture by itself (and re-arms after a watchdog brake)
  kBrake = 3,   ///< engage the brakes
};

/// Status bits of a state packet: what the robot is doing.
namespace status {
inline constexpr std::uint32_t kTorque = 1u << 0;   ///< applying the controller's torque
inline constexpr std::uint32_t kHolding = 1u << 1;  ///< holding its posture by itself
inline constexpr std::uint32_t kBraked = 1u << 2;   ///< brakes engaged
}  // namespace status

/// Fault bits of a state packet: why the robot is not doing what it was asked. They stay set until
/// the controller re-arms the robot with a hold command.
namespace fault {
inline constexpr std::uint32_t kWatchdog = 1u << 0;   ///< no valid command within the watchdog: braked
inline constexpr std::uint32_t kNonFinite = 1u << 1;  ///< a command held NaN or inf (refused at decode)
}  // namespace fault

/// Robot → controller, once per robot tick.
struct StatePacket {
  std::uint64_t sequence = 0;          ///< counts up by one per packet sent
  std::uint64_t command_sequence = 0;  ///< the last command the robot accepted (0: none yet)
  double robot_time = 0.0;             ///< s, on the robot's clock
  core::Vector7 q = core::Vector7::Zero();    ///< rad
  core::Vector7 dq = core::Vector7::Zero();   ///< rad/s
  core::Vector7 tau = core::Vector7::Zero();  ///< N·m applied during the last robot tick
  std::uint32_t status = 0;  ///< status:: bits
  std::uint32_t faults = 0;  ///< fault:: bits
};

/// Controller → robot, once per controller tick.
struct CommandPacket {
  std::uint64_t sequence = 0;        ///< counts up from 1 per packet sent
  std::uint64_t state_sequence = 0;  ///< the state this command answers
  core::Vector7 tau = core::Vector7::Zero();  ///< N·m (kTorque)
  CommandMode mode = CommandMode::kHold;
};

inline constexpr std::size_t kStatePacketSize = 4 + 2 + 2 + 8 + 8 + 8 + 3 * 7 * 8 + 4 + 4 + 4;  // 212
inline constexpr std::size_t kCommandPacketSize = 4 + 2 + 2 + 8 + 8 + 7 * 8 + 1 + 3 + 4;        // 88
/// Large enough for any packet of any version: a receive buffer.
inline constexpr std::size_t kMaxDatagram = 512;

using StateBytes = std::array<std::uint8_t, kStatePacketSize>;
using CommandBytes = std::array<std::uint8_t, kCommandPacketSize>;

void encode(const StatePacket& packet, StateBytes& out) noexcept;
void encode(const CommandPacket& packet, CommandBytes& out) noexcept;

/// Why a datagram was refused. Checked in this order: another version (a known magic), size,
/// magic, type, CRC, then the content (a command's mode, then NaN/inf).
enum class DecodeError {
  kNone,
  kSize,       ///< not this packet type's length
  kMagic,      ///< not an exoservo packet
  kVersion,    ///< an exoservo packet of another protocol version (see packet_version)
  kType,       ///< the other direction's packet
  kCrc,        ///< corrupted on the way
  kNonFinite,  ///< NaN or inf in a value
  kMode,       ///< an unknown command mode
};
const char* to_string(DecodeError error) noexcept;

DecodeError decode(const std::uint8_t* data, std::size_t size, StatePacket& out) noexcept;
DecodeError decode(const std::uint8_t* data, std::size_t size, CommandPacket& out) noexcept;

/// The protocol version a datagram declares, or 0 when it does not start with kPacketMagic.
std::uint16_t packet_version(const std::uint8_t* data, std::size_t size) noexcept;

/// CRC-32 (IEEE 802.3, as zlib and Ethernet compute it) of `size` bytes.
std::uint32_t crc32(const std::uint8_t* data, std::size_t size) noexcept;

const char* to_string(CommandMode mode) noexcept;

}  // namespace exoservo::robotlink
