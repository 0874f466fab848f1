#include "ShareRoute.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>

#include <cstring>

#include "MBUtils.h"

HostResolver systemResolver() {
  return [](const std::string& host) -> std::optional<std::string> {
    in_addr numeric{};
    if (inet_pton(AF_INET, host.c_str(), &numeric) == 1) return host;
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* found = nullptr;
    if (getaddrinfo(host.c_str(), nullptr, &hints, &found) != 0 || !found) return std::nullopt;
    char text[INET_ADDRSTRLEN] = {};
    const auto* sin = reinterpret_cast<const sockaddr_in*>(found->ai_addr);
    inet_ntop(AF_INET, &sin->sin_addr, text, sizeof text);
    freeaddrinfo(found);
    return std::string(text);
  };
}

bool isLoopbackAddress(const std::string& ip) { return strBegins(ip, "127."); }

bool ShareRoute::isLoopback() const { return !isMulticast() && isLoopbackAddress(ip); }

std::string ShareRoute::text() const {
  if (isMulticast()) return "multicast_" + std::to_string(channel);
  return host + ":" + std::to_string(port);
}

std::string ShareRoute::summaryText() const {
  std::string s = host + ":" + std::to_string(port);
  if (isMulticast()) s += ":multicast_" + std::to_string(channel);
  return s;
}

namespace {

bool parseUnsigned(const std::string& text, unsigned long max, unsigned long& value) {
  if (text.empty() || text.size() > 10) return false;
  for (char c : text)
    if (c < '0' || c > '9') return false;
  value = std::stoul(text);
  return value <= max;
}

}  // namespace

RouteParse parseRoute(const std::string& item, const MulticastSettings& multicast,
                      const HostResolver& resolve) {
  RouteParse out;
  if (strBegins(item, "multicast_")) {
    unsigned long n = 0;
    if (!parseUnsigned(item.substr(10), 65535, n) || multicast.base_port + n > 65535) {
      out.error = "multicast channel \"" + item + "\" is not multicast_N with N a channel number";
      return out;
    }
    ShareRoute r;
    r.kind = ShareRoute::Kind::Multicast;
    r.host = r.ip = multicast.address;
    r.channel = static_cast<unsigned>(n);
    r.port = static_cast<uint16_t>(multicast.base_port + n);
    out.route = r;
    return out;
  }
  const size_t colon = item.rfind(':');
  unsigned long port = 0;
  if (colon == std::string::npos || colon == 0 ||
      !parseUnsigned(item.substr(colon + 1), 65535, port)) {
    out.error = "IPV4Address::IPV4Address " + item + " is not of host:port format";
    return out;
  }
  ShareRoute r;
  r.host = item.substr(0, colon);
  r.port = static_cast<uint16_t>(port);
  std::optional<std::string> ip = resolve(r.host);
  if (!ip) {
    out.error = "failed name lookup on " + r.host;
    return out;
  }
  r.ip = *ip;
  out.route = r;
  return out;
}
