// A non-blocking UDP socket (POSIX). Binds to loopback unless the caller names another address.
#pragma once

#include "exoservo/robotlink/channel.hpp"

namespace exoservo::robotlink {

class UdpSocket final : public Channel {
 public:
  /// Binds to `local` (port 0: any free port). Throws DriverError naming the address on failure.
  explicit UdpSocket(const Endpoint& local);
  ~UdpSocket() override;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  bool send(const Endpoint& to, const std::uint8_t* data, std::size_t size) noexcept override;
  std::size_t receive(std::uint8_t* buffer, std::size_t capacity, Endpoint& from) noexcept override;
  bool wait(double timeout_s) noexcept override;

  /// The address and port actually bound (the port the OS chose for port 0).
  Endpoint local() const noexcept { return local_; }

 private:
  int fd_ = -1;
  Endpoint local_;
};

}  // namespace exoservo::robotlink
