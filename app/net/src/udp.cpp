#include "vsss/net/udp.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace vsss::net {
namespace {

sockaddr_in toSockaddr(const Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(e.port);
  a.sin_addr.s_addr = htonl(e.ip);
  return a;
}

int openSocket() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  return fd;
}

constexpr std::size_t kMaxDatagram = 65536;

}  // namespace

UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UdpSocket UdpSocket::listen(const Endpoint& local, const std::string& what) {
  UdpSocket s(openSocket());
  const int one = 1;
  if (local.multicast()) {  // several programs on one machine may listen to one group
    ::setsockopt(s.fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  }
  // Room for a burst of frames while a client is busy (the default is about 200 KiB).
  const int rcvbuf = 1 << 20;
  ::setsockopt(s.fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  const sockaddr_in a = toSockaddr(local);
  if (::bind(s.fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    throw std::invalid_argument(what + ": cannot listen on " + local.str() + ": " +
                                std::strerror(errno));
  }
  if (local.multicast()) {
    ip_mreq m{};
    m.imr_multiaddr.s_addr = htonl(local.ip);
    m.imr_interface.s_addr = htonl(INADDR_ANY);
    if (::setsockopt(s.fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0) {
      throw std::invalid_argument(what + ": cannot join " + local.str() + ": " +
                                  std::strerror(errno));
    }
  }
  return s;
}

UdpSocket UdpSocket::sender(bool any_source) {
  UdpSocket s(openSocket());
  Endpoint from{any_source ? 0u : 0x7f000001u, 0};
  const sockaddr_in a = toSockaddr(from);
  if (::bind(s.fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    throw std::runtime_error(std::string("cannot bind a sending socket: ") + std::strerror(errno));
  }
  const int sndbuf = 1 << 20;
  ::setsockopt(s.fd_, SOL_SOCKET, SO_SNDBUF, &sndbuf, sizeof sndbuf);
  if (any_source) {
    const unsigned char ttl = 1;  // multicast stays on the local network
    ::setsockopt(s.fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
  }
  return s;
}

bool UdpSocket::sendTo(const Endpoint& to, const std::string& bytes) const {
  const sockaddr_in a = toSockaddr(to);
  const ssize_t n =
      ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  return n == static_cast<ssize_t>(bytes.size());
}

std::optional<std::string> UdpSocket::receive(Endpoint* from) const {
  thread_local std::vector<char> buf(kMaxDatagram);
  sockaddr_in a{};
  socklen_t len = sizeof a;
  const ssize_t n =
      ::recvfrom(fd_, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&a), &len);
  if (n < 0) return std::nullopt;  // EAGAIN, or an ICMP error from an earlier send
  if (from) *from = {ntohl(a.sin_addr.s_addr), ntohs(a.sin_port)};
  return std::string(buf.data(), static_cast<std::size_t>(n));
}

Endpoint UdpSocket::local() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  return {ntohl(a.sin_addr.s_addr), ntohs(a.sin_port)};
}

std::vector<int> waitReadable(const std::vector<const UdpSocket*>& sockets, double timeout_s) {
  std::vector<pollfd> fds;
  for (const UdpSocket* s : sockets) fds.push_back({s->fd(), POLLIN, 0});
  const int ms = timeout_s <= 0 ? 0 : static_cast<int>(std::ceil(timeout_s * 1000.0));
  std::vector<int> ready;
  int n = ::poll(fds.data(), fds.size(), ms);
  if (n < 0 && errno == EINTR) n = 0;
  for (std::size_t i = 0; n > 0 && i < fds.size(); ++i) {
    if (fds[i].revents & (POLLIN | POLLERR)) ready.push_back(static_cast<int>(i));
  }
  return ready;
}

}  // namespace vsss::net
