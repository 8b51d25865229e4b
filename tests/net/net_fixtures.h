#pragma once
// Helpers for the network tests: free loopback ports and bit-exact comparison. Everything here
// stays on 127.0.0.1.
#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "vsss/net/udp.h"

namespace vsss::net::testing {

// A UDP port on 127.0.0.1 that nobody holds right now (the kernel's pick, released again).
inline std::uint16_t freePort() {
  const UdpSocket s = UdpSocket::listen({0x7f000001, 0}, "test");
  return s.local().port;
}

// Calls `attempt` again, up to 5 times in all, when it fails because a port that freePort() gave
// was bound by someone else before the code under test bound it: a released port is free for
// anyone, this test's other sockets (port 0 picks) and tests running alongside included.
// `attempt` picks its ports itself, so each try has fresh ones.
template <class Attempt>
auto retryOnPortClash(Attempt&& attempt) {
  for (int tries = 1;; ++tries) {
    try {
      return attempt();
    } catch (const std::invalid_argument& e) {
      const bool clash =
          std::string_view(e.what()).find("Address already in use") != std::string_view::npos;
      if (!clash || tries == 5) throw;
    }
  }
}

inline Endpoint loopback(std::uint16_t port) {
  return {0x7f000001, port};
}

inline bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace vsss::net::testing
