#include "exoservo/robotlink/protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace exoservo::robotlink {
namespace {

StatePacket sample_state() {
  StatePacket p;
  p.sequence = 0x0102030405060708ULL;
  p.command_sequence = 41;
  p.robot_time = 12.3456789;
  for (int j = 0; j < core::kDof; ++j) {
    p.q[j] = 0.1 * (j + 1);
    p.dq[j] = -0.01 * j;
    p.tau[j] = 3.0 - j;
  }
  p.status = status::kTorque;
  p.faults = fault::kWatchdog;
  return p;
}

// Rewrites the trailing CRC after a deliberate change, so that only the change is tested.
template <std::size_t N>
void reseal(std::array<std::uint8_t, N>& bytes) {
  const std::uint32_t crc = crc32(bytes.data(), N - 4);
  for (int i = 0; i < 4; ++i) bytes[N - 4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
}

TEST(Crc32, MatchesTheStandardCheckValue) {
  // The CRC-32/ISO-HDLC catalogue's check value for "123456789" (the CRC zlib and Ethernet use).
  const std::string text = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()), 0xCBF43926u);
}

TEST(Protocol, PacketSizesAreWhatDocsProtocolSays) {
  EXPECT_EQ(kStatePacketSize, 212u);
  EXPECT_EQ(kCommandPacketSize, 88u);
}

TEST(Protocol, StateRoundTripsExactly) {
  const StatePacket p = sample_state();
  StateBytes bytes;
  encode(p, bytes);
  StatePacket back;
  ASSERT_EQ(decode(bytes.data(), bytes.size(), back), DecodeError::kNone);
  EXPECT_EQ(back.sequence, p.sequence);
  EXPECT_EQ(back.command_sequence, p.command_sequence);
  EXPECT_EQ(back.robot_time, p.robot_time);
  EXPECT_EQ(back.q, p.q);
  EXPECT_EQ(back.dq, p.dq);
  EXPECT_EQ(back.tau, p.tau);
  EXPECT_EQ(back.status, p.status);
  EXPECT_EQ(back.faults, p.faults);
}

TEST(Protocol, CommandRoundTripsExactly) {
  CommandPacket p;
  p.sequence = 7;
  p.state_sequence = 99;
  p.tau << 1.5, -2.25, 3, 0, -0.125, 1e-3, -7;
  p.mode = CommandMode::kTorque;
  CommandBytes bytes;
  encode(p, bytes);
  CommandPacket back;
  ASSERT_EQ(decode(bytes.data(), bytes.size(), back), DecodeError::kNone);
  EXPECT_EQ(back.sequence, 7u);
  EXPECT_EQ(back.state_sequence, 99u);
  EXPECT_EQ(back.tau, p.tau);
  EXPECT_EQ(back.mode, CommandMode::kTorque);
}

TEST(Protocol, WireLayoutIsLittleEndianAsDocumented) {
  StateBytes bytes;
  encode(sample_state(), bytes);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "EXOS");
  EXPECT_EQ(bytes[4], 1);  // version 1, little-endian u16
  EXPECT_EQ(bytes[5], 0);
  EXPECT_EQ(bytes[6], 1);  // type 1: state
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(bytes[8 + static_cast<std::size_t>(i)], 8 - i) << "sequence byte " << i;
  }
  // robot_time at offset 24, IEEE 754 binary64, little-endian.
  const double t = 12.3456789;
  std::uint64_t bits = 0;
  std::memcpy(&bits, &t, sizeof bits);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(bytes[24 + static_cast<std::size_t>(i)], static_cast<std::uint8_t>(bits >> (8 * i)));
  }
}

TEST(Protocol, EverySingleBitFlipIsRefused) {
  StateBytes good;
  encode(sample_state(), good);
  for (std::size_t byte = 0; byte < good.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      StateBytes bad = good;
      bad[byte] = static_cast<std::uint8_t>(bad[byte] ^ (1u << bit));
      StatePacket out;
      EXPECT_NE(decode(bad.data(), bad.size(), out), DecodeError::kNone) << "byte " << byte << " bit " << bit;
    }
  }
}

TEST(Protocol, TruncatedAndOverlongDatagramsAreRefusedBySize) {
  StateBytes good;
  encode(sample_state(), good);
  StatePacket out;
  for (std::size_t n = 0; n < good.size(); ++n) {
    EXPECT_EQ(decode(good.data(), n, out), DecodeError::kSize) << n << " bytes";
  }
  std::array<std::uint8_t, kStatePacketSize + 1> longer{};
  std::memcpy(longer.data(), good.data(), good.size());
  EXPECT_EQ(decode(longer.data(), longer.size(), out), DecodeError::kSize);
  CommandPacket command;
  EXPECT_EQ(decode(good.data(), good.size(), command), DecodeError::kSize);  // a state is no command
}

TEST(Protocol, AnotherVersionIsNamedAsSuch) {
  StateBytes bytes;
  encode(sample_state(), bytes);
  bytes[4] = 2;
  reseal(bytes);
  StatePacket out;
  EXPECT_EQ(decode(bytes.data(), bytes.size(), out), DecodeError::kVersion);
  EXPECT_EQ(packet_version(bytes.data(), bytes.size()), 2);
  // A version-2 packet of another length is still recognised as another version, not as garbage.
  EXPECT_EQ(decode(bytes.data(), 100, out), DecodeError::kVersion);
  bytes[0] = 'X';
  EXPECT_EQ(packet_version(bytes.data(), bytes.size()), 0);
  EXPECT_EQ(decode(bytes.data(), bytes.size(), out), DecodeError::kMagic);
}

TEST(Protocol, NonFiniteValuesAreRefusedEvenWithAGoodCrc) {
  StatePacket p = sample_state();
  p.dq[3] = std::numeric_limits<double>::quiet_NaN();
  StateBytes bytes;
  encode(p, bytes);
  StatePacket out;
  out.sequence = 5;
  EXPECT_EQ(decode(bytes.data(), bytes.size(), out), DecodeError::kNonFinite);
  EXPECT_EQ(out.sequence, 5u) << "a refused packet leaves the output alone";

  CommandPacket c;
  c.tau[6] = std::numeric_limits<double>::infinity();
  c.mode = CommandMode::kTorque;
  CommandBytes cb;
  encode(c, cb);
  CommandPacket cout;
  EXPECT_EQ(decode(cb.data(), cb.size(), cout), DecodeError::kNonFinite);
}

TEST(Protocol, UnknownCommandModesAreRefused) {
  CommandPacket c;
  CommandBytes bytes;
  encode(c, bytes);
  CommandPacket out;
  for (std::uint8_t mode : {0, 4, 255}) {
    bytes[16 + 8 + 56] = mode;  // the mode byte follows the header, two sequences and τ
    reseal(bytes);
    EXPECT_EQ(decode(bytes.data(), bytes.size(), out), DecodeError::kMode) << int(mode);
  }
}

}  // namespace
}  // namespace exoservo::robotlink
