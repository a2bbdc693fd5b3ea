// Non-blocking UDP for DIS: unicast, broadcast or multicast, port 3000 by default.
//
// Neither sending nor receiving ever waits: a full send buffer drops the datagram (DIS is
// designed for loss, the next update or heartbeat replaces it) and an empty receive queue
// returns at once, so the network can never stall the simulation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "avalon/dis/entity_state_pdu.h"

namespace avalon {

enum class UdpMode {
  kUnicast,    ///< to one host
  kBroadcast,  ///< to a subnet's broadcast address (SO_BROADCAST)
  kMulticast,  ///< to a group in 224.0.0.0/4; receivers join it
};

struct UdpSettings {
  UdpMode mode = UdpMode::kBroadcast;
  /// Where datagrams go: a host (unicast), a broadcast address (e.g. 192.168.1.255) or a
  /// multicast group (e.g. 239.1.2.3); dotted IPv4.
  std::string destination = "255.255.255.255";
  std::uint16_t destination_port = kDisDefaultPort;
  /// Local address and port to receive on; port 0 picks a free one (see UdpSocket::local_port).
  std::string bind_address = "0.0.0.0";
  std::uint16_t local_port = kDisDefaultPort;
  bool receive = true;  ///< bind so that datagrams can be received
  /// Multicast only: interface address to join and send on, hop limit, and whether this host's
  /// own datagrams are looped back to it.
  std::string multicast_interface = "0.0.0.0";
  int multicast_ttl = 1;
  bool multicast_loopback = true;
};

/// One non-blocking IPv4 UDP socket. Not copyable; movable.
class UdpSocket {
 public:
  /// Opens and configures the socket. Throws ConfigError (file "udp settings", the field) for an
  /// address that does not parse or does not suit the mode, and std::system_error when the
  /// operating system refuses (port in use without SO_REUSEADDR, no such interface).
  explicit UdpSocket(const UdpSettings& settings);
  ~UdpSocket();
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// Sends one datagram to the destination. Returns false (and counts it) when the datagram could
  /// not be handed to the kernel now; never blocks, never throws.
  bool Send(const std::uint8_t* data, std::size_t size);
  /// Receives one pending datagram into buffer. Returns its size, or -1 when none is pending (or
  /// on an error, counted in receive_errors). A datagram longer than capacity is cut (and reported
  /// with its full size, so size > capacity means "truncated").
  std::ptrdiff_t Receive(std::uint8_t* buffer, std::size_t capacity);

  /// The port actually bound [host order]; 0 when not receiving.
  std::uint16_t local_port() const { return local_port_; }
  std::uint64_t send_failures() const { return send_failures_; }
  std::uint64_t receive_errors() const { return receive_errors_; }

 private:
  int fd_ = -1;
  std::uint32_t destination_address_ = 0;  // network order
  std::uint16_t destination_port_ = 0;     // host order
  std::uint16_t local_port_ = 0;
  std::uint64_t send_failures_ = 0;
  std::uint64_t receive_errors_ = 0;
};

}  // namespace avalon
