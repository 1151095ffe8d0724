#include "exoservo/robotlink/udp_socket.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>

#include "exoservo/core/error.hpp"

namespace exoservo::robotlink {
namespace {

sockaddr_in to_sockaddr(const Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(e.address);
  a.sin_port = htons(e.port);
  return a;
}

}  // namespace

std::string Endpoint::to_string() const {
  return std::to_string(address >> 24) + "." + std::to_string((address >> 16) & 0xFF) + "." +
         std::to_string((address >> 8) & 0xFF) + "." + std::to_string(address & 0xFF) + ":" + std::to_string(port);
}

Endpoint parse_udp_url(const std::string& url, const std::string& what) {
  const std::string prefix = "udp://";
  const auto bad = [&](const std::string& why) {
    return InputError(what + " " + url + ": " + why + " (expected udp://HOST:PORT, e.g. udp://127.0.0.1:47000)");
  };
  if (url.compare(0, prefix.size(), prefix) != 0) throw bad("not a udp:// address");
  const std::string rest = url.substr(prefix.size());
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string::npos) throw bad("no port");
  std::string host = rest.substr(0, colon);
  const std::string port_text = rest.substr(colon + 1);
  if (host == "localhost") host = "127.0.0.1";
  in_addr addr{};
  if (inet_pton(AF_INET, host.c_str(), &addr) != 1) throw bad("'" + host + "' is not an IPv4 address");
  if (port_text.empty() || port_text.find_first_not_of("0123456789") != std::string::npos || port_text.size() > 5) {
    throw bad("'" + port_text + "' is not a port");
  }
  const long port = std::stol(port_text);
  if (port < 1 || port > 65535) throw bad("port " + port_text + " is outside 1..65535");
  return {ntohl(addr.s_addr), static_cast<std::uint16_t>(port)};
}

UdpSocket::UdpSocket(const Endpoint& local) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw DriverError(std::string("UDP socket: ") + std::strerror(errno));
  const sockaddr_in a = to_sockaddr(local);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const int err = errno;
    ::close(fd_);
    throw DriverError("UDP: cannot bind " + local.to_string() + ": " + std::strerror(err));
  }
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len);
  local_ = {ntohl(bound.sin_addr.s_addr), ntohs(bound.sin_port)};
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSocket::send(const Endpoint& to, const std::uint8_t* data, std::size_t size) noexcept {
  const sockaddr_in a = to_sockaddr(to);
  return ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&a), sizeof a) == static_cast<ssize_t>(size);
}

std::size_t UdpSocket::receive(std::uint8_t* buffer, std::size_t capacity, Endpoint& from) noexcept {
  for (;;) {
    sockaddr_in a{};
    socklen_t len = sizeof a;
    const ssize_t n = ::recvfrom(fd_, buffer, capacity, 0, reinterpret_cast<sockaddr*>(&a), &len);
    if (n < 0) {
      if (errno == EINTR) continue;
      return 0;  // EAGAIN: nothing waits; ECONNREFUSED (an ICMP from a closed port): nothing to read
    }
    if (n == 0) continue;  // an empty datagram carries nothing: take the next
    from = {ntohl(a.sin_addr.s_addr), ntohs(a.sin_port)};
    return static_cast<std::size_t>(n);
  }
}

bool UdpSocket::wait(double timeout_s) noexcept {
  // An ICMP "port unreachable" (nothing listens at the robot's address yet) wakes poll with
  // POLLERR: clear it and wait out the rest of the time, rather than return at once.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::max(0.0, timeout_s));
  for (;;) {
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(std::ceil(std::max(0.0, left) * 1000.0))) <= 0) return false;
    if ((p.revents & POLLIN) != 0) return true;
    int error = 0;
    socklen_t len = sizeof error;
    ::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &error, &len);
    if (left <= 0.0) return false;
  }
}

}  // namespace exoservo::robotlink
