#pragma once
// A UDP socket (IPv4, non-blocking) and a wait on several of them. The only socket code of the
// project: everything above speaks in datagrams (std::string of bytes) and endpoints.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vsss/net/address.h"

namespace vsss::net {

class UdpSocket {
 public:
  // A socket that receives on `local` (a multicast group is joined, and the port may be shared
  // with other listeners). Throws std::invalid_argument naming `what` when the port is taken.
  static UdpSocket listen(const Endpoint& local, const std::string& what);
  // A socket that only sends, from an ephemeral port on 127.0.0.1 (or any address when
  // `any_source`, needed to reach other hosts).
  static UdpSocket sender(bool any_source = false);

  UdpSocket(UdpSocket&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  UdpSocket& operator=(UdpSocket&& o) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  // False when the kernel refused (nobody listening is not an error for UDP).
  bool sendTo(const Endpoint& to, const std::string& bytes) const;
  // The next datagram, if one is waiting (never blocks).
  std::optional<std::string> receive(Endpoint* from = nullptr) const;
  // The local endpoint (after listen with port 0: the port the kernel chose).
  Endpoint local() const;
  int fd() const { return fd_; }

 private:
  explicit UdpSocket(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// Waits up to `timeout_s` (0: just look) until one of `sockets` has a datagram. Returns the
// indices that are readable (empty on timeout).
std::vector<int> waitReadable(const std::vector<const UdpSocket*>& sockets, double timeout_s);

}  // namespace vsss::net
