#include "avalon/dis/udp_transport.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>
#include <utility>

#include "avalon/error.h"

namespace avalon {
namespace {

constexpr const char* kWhere = "udp settings";

std::uint32_t ParseAddress(const std::string& text, const char* field) {
  in_addr address{};
  if (inet_pton(AF_INET, text.c_str(), &address) != 1) {
    throw ConfigError(kWhere, 0, field, "not a dotted IPv4 address: \"" + text + "\"");
  }
  return address.s_addr;
}

bool IsMulticast(std::uint32_t address_network_order) {
  return (ntohl(address_network_order) >> 28) == 0xE;  // 224.0.0.0/4
}

[[noreturn]] void ThrowSystem(const char* what) {
  throw std::system_error(errno, std::generic_category(), what);
}

void SetOption(int fd, int level, int name, const void* value, socklen_t size, const char* what) {
  if (setsockopt(fd, level, name, value, size) != 0) ThrowSystem(what);
}

// Closes the socket if construction throws half-way.
struct FdGuard {
  int fd;
  ~FdGuard() {
    if (fd >= 0) close(fd);
  }
};

}  // namespace

UdpSocket::UdpSocket(const UdpSettings& settings) {
  // Validate everything before touching the operating system.
  destination_address_ = ParseAddress(settings.destination, "destination");
  destination_port_ = settings.destination_port;
  const std::uint32_t bind_address = ParseAddress(settings.bind_address, "bind_address");
  const std::uint32_t interface_address =
      ParseAddress(settings.multicast_interface, "multicast_interface");
  if (settings.mode == UdpMode::kMulticast && !IsMulticast(destination_address_)) {
    throw ConfigError(
        kWhere, 0, "destination",
        "multicast needs a group in 224.0.0.0/4, got \"" + settings.destination + "\"");
  }
  if (settings.mode != UdpMode::kMulticast && IsMulticast(destination_address_)) {
    throw ConfigError(kWhere, 0, "mode",
                      "destination \"" + settings.destination + "\" is a multicast group");
  }
  if (destination_port_ == 0) throw ConfigError(kWhere, 0, "destination_port", "must be > 0");
  if (settings.multicast_ttl < 0 || settings.multicast_ttl > 255) {
    throw ConfigError(kWhere, 0, "multicast_ttl", "must be in 0..255");
  }

  FdGuard guard{socket(AF_INET, SOCK_DGRAM, 0)};
  if (guard.fd < 0) ThrowSystem("socket");
  const int flags = fcntl(guard.fd, F_GETFL, 0);
  if (flags < 0 || fcntl(guard.fd, F_SETFL, flags | O_NONBLOCK) != 0) ThrowSystem("O_NONBLOCK");
  const int one = 1;
  // Several DIS applications on one host share port 3000.
  SetOption(guard.fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one, "SO_REUSEADDR");
  if (settings.mode == UdpMode::kBroadcast) {
    SetOption(guard.fd, SOL_SOCKET, SO_BROADCAST, &one, sizeof one, "SO_BROADCAST");
  }
  if (settings.mode == UdpMode::kMulticast) {
    const unsigned char ttl = static_cast<unsigned char>(settings.multicast_ttl);
    const unsigned char loop = settings.multicast_loopback ? 1 : 0;
    in_addr iface{};
    iface.s_addr = interface_address;
    SetOption(guard.fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl, "IP_MULTICAST_TTL");
    SetOption(guard.fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop, "IP_MULTICAST_LOOP");
    SetOption(guard.fd, IPPROTO_IP, IP_MULTICAST_IF, &iface, sizeof iface, "IP_MULTICAST_IF");
  }
  if (settings.receive) {
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = bind_address;
    local.sin_port = htons(settings.local_port);
    if (bind(guard.fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
      ThrowSystem("bind");
    }
    socklen_t length = sizeof local;
    if (getsockname(guard.fd, reinterpret_cast<sockaddr*>(&local), &length) != 0) {
      ThrowSystem("getsockname");
    }
    local_port_ = ntohs(local.sin_port);
    if (settings.mode == UdpMode::kMulticast) {
      ip_mreq request{};
      request.imr_multiaddr.s_addr = destination_address_;
      request.imr_interface.s_addr = interface_address;
      SetOption(guard.fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &request, sizeof request,
                "IP_ADD_MEMBERSHIP");
    }
  }
  fd_ = std::exchange(guard.fd, -1);
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) close(fd_);
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      destination_address_(other.destination_address_),
      destination_port_(other.destination_port_),
      local_port_(other.local_port_),
      send_failures_(other.send_failures_),
      receive_errors_(other.receive_errors_) {}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    destination_address_ = other.destination_address_;
    destination_port_ = other.destination_port_;
    local_port_ = other.local_port_;
    send_failures_ = other.send_failures_;
    receive_errors_ = other.receive_errors_;
  }
  return *this;
}

bool UdpSocket::Send(const std::uint8_t* data, std::size_t size) {
  if (fd_ < 0 || data == nullptr) {
    ++send_failures_;
    return false;
  }
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = destination_address_;
  to.sin_port = htons(destination_port_);
  const ssize_t sent = sendto(fd_, data, size, MSG_DONTWAIT | MSG_NOSIGNAL,
                              reinterpret_cast<const sockaddr*>(&to), sizeof to);
  if (sent != static_cast<ssize_t>(size)) {
    ++send_failures_;
    return false;
  }
  return true;
}

std::ptrdiff_t UdpSocket::Receive(std::uint8_t* buffer, std::size_t capacity) {
  if (fd_ < 0 || local_port_ == 0) return -1;
  // MSG_TRUNC makes Linux report the datagram's full length even when it was cut.
  const ssize_t n = recv(fd_, buffer, capacity, MSG_DONTWAIT | MSG_TRUNC);
  if (n < 0) {
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) ++receive_errors_;
    return -1;
  }
  return n;
}

}  // namespace avalon
