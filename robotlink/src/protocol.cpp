#include "exoservo/robotlink/protocol.hpp"

#include <boost/crc.hpp>

#include <cmath>
#include <cstring>

namespace exoservo::robotlink {
namespace {

// Explicit little-endian stores and loads: the wire format does not depend on the host.
class Writer {
 public:
  explicit Writer(std::uint8_t* p) : p_(p) {}
  void u8(std::uint8_t v) { *p_++ = v; }
  void u16(std::uint16_t v) {
    for (int i = 0; i < 2; ++i) *p_++ = static_cast<std::uint8_t>(v >> (8 * i));
  }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) *p_++ = static_cast<std::uint8_t>(v >> (8 * i));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) *p_++ = static_cast<std::uint8_t>(v >> (8 * i));
  }
  void f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void vec7(const core::Vector7& v) {
    for (int j = 0; j < core::kDof; ++j) f64(v[j]);
  }

 private:
  std::uint8_t* p_;
};

class Reader {
 public:
  explicit Reader(const std::uint8_t* p) : p_(p) {}
  std::uint8_t u8() { return *p_++; }
  std::uint16_t u16() {
    std::uint16_t v = 0;
    for (int i = 0; i < 2; ++i) v = static_cast<std::uint16_t>(v | (std::uint16_t{*p_++} << (8 * i)));
    return v;
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t{*p_++} << (8 * i);
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t{*p_++} << (8 * i);
    return v;
  }
  double f64() {
    const std::uint64_t bits = u64();
    double v = 0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  core::Vector7 vec7() {
    core::Vector7 v;
    for (int j = 0; j < core::kDof; ++j) v[j] = f64();
    return v;
  }
  void skip(std::size_t n) { p_ += n; }

 private:
  const std::uint8_t* p_;
};

void header(Writer& w, PacketType type) {
  w.u32(kPacketMagic);
  w.u16(kProtocolVersion);
  w.u16(static_cast<std::uint16_t>(type));
}

// Size, magic, version, type and CRC, in that order; on success the reader stands after the header.
DecodeError check(const std::uint8_t* data, std::size_t size, std::size_t expected, PacketType type) noexcept {
  if (size >= 8 && packet_version(data, size) != 0 && packet_version(data, size) != kProtocolVersion) {
    return DecodeError::kVersion;  // before the size: another version may have another length
  }
  if (size != expected) return DecodeError::kSize;
  Reader r(data);
  if (r.u32() != kPacketMagic) return DecodeError::kMagic;
  if (r.u16() != kProtocolVersion) return DecodeError::kVersion;
  if (r.u16() != static_cast<std::uint16_t>(type)) return DecodeError::kType;
  Reader tail(data + size - 4);
  if (tail.u32() != crc32(data, size - 4)) return DecodeError::kCrc;
  return DecodeError::kNone;
}

}  // namespace

std::uint32_t crc32(const std::uint8_t* data, std::size_t size) noexcept {
  boost::crc_32_type crc;
  crc.process_bytes(data, size);
  return crc.checksum();
}

std::uint16_t packet_version(const std::uint8_t* data, std::size_t size) noexcept {
  if (size < 6) return 0;
  Reader r(data);
  if (r.u32() != kPacketMagic) return 0;
  return r.u16();
}

void encode(const StatePacket& p, StateBytes& out) noexcept {
  Writer w(out.data());
  header(w, PacketType::kState);
  w.u64(p.sequence);
  w.u64(p.command_sequence);
  w.f64(p.robot_time);
  w.vec7(p.q);
  w.vec7(p.dq);
  w.vec7(p.tau);
  w.u32(p.status);
  w.u32(p.faults);
  w.u32(crc32(out.data(), out.size() - 4));
}

void encode(const CommandPacket& p, CommandBytes& out) noexcept {
  Writer w(out.data());
  header(w, PacketType::kCommand);
  w.u64(p.sequence);
  w.u64(p.state_sequence);
  w.vec7(p.tau);
  w.u8(static_cast<std::uint8_t>(p.mode));
  w.u8(0);
  w.u8(0);
  w.u8(0);
  w.u32(crc32(out.data(), out.size() - 4));
}

DecodeError decode(const std::uint8_t* data, std::size_t size, StatePacket& out) noexcept {
  if (const DecodeError e = check(data, size, kStatePacketSize, PacketType::kState); e != DecodeError::kNone) {
    return e;
  }
  Reader r(data + 8);
  StatePacket p;
  p.sequence = r.u64();
  p.command_sequence = r.u64();
  p.robot_time = r.f64();
  p.q = r.vec7();
  p.dq = r.vec7();
  p.tau = r.vec7();
  p.status = r.u32();
  p.faults = r.u32();
  if (!std::isfinite(p.robot_time) || !p.q.allFinite() || !p.dq.allFinite() || !p.tau.allFinite()) {
    return DecodeError::kNonFinite;
  }
  out = p;
  return DecodeError::kNone;
}

DecodeError decode(const std::uint8_t* data, std::size_t size, CommandPacket& out) noexcept {
  if (const DecodeError e = check(data, size, kCommandPacketSize, PacketType::kCommand); e != DecodeError::kNone) {
    return e;
  }
  Reader r(data + 8);
  CommandPacket p;
  p.sequence = r.u64();
  p.state_sequence = r.u64();
  p.tau = r.vec7();
  const std::uint8_t mode = r.u8();
  if (mode < static_cast<std::uint8_t>(CommandMode::kTorque) || mode > static_cast<std::uint8_t>(CommandMode::kBrake)) {
    return DecodeError::kMode;
  }
  p.mode = static_cast<CommandMode>(mode);
  if (!p.tau.allFinite()) {
    return DecodeError::kNonFinite;
  }
  out = p;
  return DecodeError::kNone;
}

const char* to_string(DecodeError error) noexcept {
  switch (error) {
    case DecodeError::kNone: return "ok";
    case DecodeError::kSize: return "wrong size";
    case DecodeError::kMagic: return "not an exoservo packet";
    case DecodeError::kVersion: return "another protocol version";
    case DecodeError::kType: return "wrong packet type";
    case DecodeError::kCrc: return "CRC mismatch";
    case DecodeError::kNonFinite: return "NaN or inf in a value";
    case DecodeError::kMode: return "unknown command mode";
  }
  return "unknown";
}

const char* to_string(CommandMode mode) noexcept {
  switch (mode) {
    case CommandMode::kTorque: return "torque";
    case CommandMode::kHold: return "hold";
    case CommandMode::kBrake: return "brake";
  }
  return "unknown";
}

}  // namespace exoservo::robotlink
