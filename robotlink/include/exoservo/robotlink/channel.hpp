// Where packets travel: a UDP socket (udp_socket.hpp) or, for tests and the fault matrix, an
// in-process pair of queues (memory_channel.hpp). Both sides of the protocol speak through this
// interface only, so the same encode/decode, filtering and watchdog code runs in every case.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace exoservo::robotlink {

/// An IPv4 address and port, host byte order.
struct Endpoint {
  std::uint32_t address = 0;
  std::uint16_t port = 0;
  bool operator==(const Endpoint& o) const noexcept { return address == o.address && port == o.port; }
  bool operator!=(const Endpoint& o) const noexcept { return !(*this == o); }
  bool is_loopback() const noexcept { return (address >> 24) == 127; }
  std::string to_string() const;  ///< "127.0.0.1:47000"
};

inline constexpr std::uint32_t kLoopback = 0x7F000001;  ///< 127.0.0.1

/// "udp://HOST:PORT" (HOST an IPv4 address or localhost; PORT 1..65535), else InputError naming
/// `what` (the option) and the text.
Endpoint parse_udp_url(const std::string& url, const std::string& what);

class Channel {
 public:
  virtual ~Channel() = default;
  /// Sends one datagram; false when it could not be sent (counted by the caller). Real-time safe.
  virtual bool send(const Endpoint& to, const std::uint8_t* data, std::size_t size) noexcept = 0;
  /// Takes one waiting datagram into `buffer` without blocking: its size, or 0 when none waits.
  /// A datagram longer than `capacity` is truncated to it. Real-time safe.
  virtual std::size_t receive(std::uint8_t* buffer, std::size_t capacity, Endpoint& from) noexcept = 0;
  /// Blocks until a datagram waits or `timeout_s` has passed; true when one waits. Not for a tick.
  virtual bool wait(double timeout_s) noexcept = 0;
};

}  // namespace exoservo::robotlink
