#pragma once
// Helpers for the network tests: free loopback ports and bit-exact comparison. Everything here
// stays on 127.0.0.1.
#include <bit>
#include <cstdint>

#include "vsss/net/udp.h"

namespace vsss::net::testing {

// A UDP port on 127.0.0.1 that nobody holds right now (the kernel's pick, released again).
inline std::uint16_t freePort() {
  const UdpSocket s = UdpSocket::listen({0x7f000001, 0}, "test");
  return s.local().port;
}

inline Endpoint loopback(std::uint16_t port) {
  return {0x7f000001, port};
}

inline bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace vsss::net::testing
