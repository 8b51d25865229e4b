#include "vsss/net/address.h"

#include <charconv>
#include <stdexcept>

namespace vsss::net {
namespace {

bool parseNumber(std::string_view s, unsigned long max, unsigned long& out) {
  if (s.empty() || s.size() > 5) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && out <= max;
}

bool parseIpv4(std::string_view s, std::uint32_t& ip) {
  ip = 0;
  for (int part = 0; part < 4; ++part) {
    const std::size_t dot = part < 3 ? s.find('.') : s.size();
    if (dot == std::string_view::npos) return false;
    unsigned long v = 0;
    if (!parseNumber(s.substr(0, dot), 255, v)) return false;
    ip = (ip << 8) | static_cast<std::uint32_t>(v);
    s = part < 3 ? s.substr(dot + 1) : std::string_view{};
  }
  return true;
}

}  // namespace

std::string Endpoint::str() const {
  return std::to_string(ip >> 24) + "." + std::to_string((ip >> 16) & 255) + "." +
         std::to_string((ip >> 8) & 255) + "." + std::to_string(ip & 255) + ":" +
         std::to_string(port);
}

Endpoint parseEndpoint(std::string_view text, std::string_view what) {
  const auto fail = [&] {
    return std::invalid_argument(std::string(what) + ": '" + std::string(text) +
                                 "' is not HOST:PORT (an IPv4 address or localhost, port 1-65535)");
  };
  const std::size_t colon = text.rfind(':');
  if (colon == std::string_view::npos) throw fail();
  const std::string_view host = text.substr(0, colon);
  Endpoint e;
  unsigned long port = 0;
  if (!parseNumber(text.substr(colon + 1), 65535, port) || port == 0) throw fail();
  e.port = static_cast<std::uint16_t>(port);
  if (host.empty() || host == "localhost") return e;
  if (!parseIpv4(host, e.ip)) throw fail();
  return e;
}

void checkReach(const Endpoint& e, const Reach& reach, std::string_view what) {
  if (e.loopback()) return;
  if (e.multicast()) {
    if (reach.multicast) return;
    throw std::invalid_argument(std::string(what) + ": " + e.str() +
                                " is a multicast group: pass --multicast to use one");
  }
  if (reach.other_hosts) return;
  throw std::invalid_argument(std::string(what) + ": " + e.str() +
                              " is not on 127.0.0.0/8: pass --other-hosts to leave this machine");
}

const Endpoint& checkListen(const Endpoint& local, const Reach& reach, std::string_view what) {
  if (local.loopback()) return local;
  if (local.multicast()) {
    if (reach.multicast) return local;
    throw std::invalid_argument(std::string(what) + ": listening on " + local.str() +
                                " joins a multicast group: pass --multicast to join one");
  }
  if (reach.other_hosts) return local;
  throw std::invalid_argument(
      std::string(what) + ": listening on " + local.str() +
      (local.ip == 0 ? " takes datagrams from every interface" : " is not on 127.0.0.0/8") +
      ": pass --other-hosts to listen beyond this machine");
}

}  // namespace vsss::net
