#pragma once
// UDP endpoints as the command line spells them ("127.0.0.1:10002") and the rule for where the
// project may send: the loopback network 127.0.0.0/8 unless the user says otherwise by flag.
#include <cstdint>
#include <string>
#include <string_view>

namespace vsss::net {

struct Endpoint {
  std::uint32_t ip = 0x7f000001;  // IPv4, host byte order; 127.0.0.1
  std::uint16_t port = 0;
  bool operator==(const Endpoint&) const = default;

  bool loopback() const { return (ip >> 24) == 127; }
  bool multicast() const { return (ip >> 28) == 0xe; }  // 224.0.0.0/4
  std::string str() const;
};

// Where sends may go beyond 127.0.0.0/8 (each needs its own flag).
struct Reach {
  bool multicast = false;    // --multicast: league groups such as 224.0.0.1
  bool other_hosts = false;  // --other-hosts: unicast to other machines
};

// "A.B.C.D:PORT", "localhost:PORT" or ":PORT" (127.0.0.1). Throws std::invalid_argument whose
// message names `what` (e.g. "--vision").
Endpoint parseEndpoint(std::string_view text, std::string_view what);

// Throws std::invalid_argument naming `what` unless `reach` allows sending to `e`.
void checkReach(const Endpoint& e, const Reach& reach, std::string_view what);

// The same rule for listening on `local`: a multicast group needs --multicast, and any address
// outside 127.0.0.0/8 (0.0.0.0 is every interface) needs --other-hosts. Returns `local`.
const Endpoint& checkListen(const Endpoint& local, const Reach& reach, std::string_view what);

}  // namespace vsss::net
