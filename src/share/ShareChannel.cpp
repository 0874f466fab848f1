#include "ShareChannel.h"

#include "MBUtils.h"

namespace {

// LCM copies into a kernel buffer this large if the system allows (net.core.rmem_max).
constexpr const char* kRecvBuf = "recv_buf_size=4194304";

std::string escapeDots(const std::string& ip) { return findReplace(ip, ".", "\\."); }

std::string udpmUrl(const std::string& group, unsigned port, int ttl) {
  return "udpm://" + group + ":" + std::to_string(port) + "?ttl=" + std::to_string(ttl) + "&" +
         kRecvBuf;
}

}  // namespace

std::optional<TransportSettings> TransportSettings::parse(const std::string& text,
                                                          const HostResolver& resolve,
                                                          std::string& error) {
  TransportSettings s;
  const std::string t = removeWhite(text);
  if (t.empty() || tolower(t) == "udpm") return s;
  s.kind = Kind::Tcpq;
  if (tolower(t) == "tcpq") return s;
  if (!strBegins(tolower(t), "tcpq://")) {
    error = "transport must be udpm, tcpq or tcpq://HOST:PORT, not \"" + text + "\"";
    return std::nullopt;
  }
  std::string rest = t.substr(7);
  const std::string host = biteString(rest, ':');
  if (host.empty() || rest.empty() || !isNumber(rest) || std::stoi(rest) <= 0 ||
      std::stoi(rest) > 65535) {
    error = "transport " + text + " is not tcpq://HOST:PORT";
    return std::nullopt;
  }
  std::optional<std::string> ip = resolve(host);
  if (!ip) {
    error = "failed name lookup on " + host;
    return std::nullopt;
  }
  s.hub = *ip + ":" + rest;
  return s;
}

std::string TransportSettings::text() const {
  return kind == Kind::Udpm ? std::string("udpm") : "tcpq://" + hub;
}

std::string shareChannel(const ShareRoute& route) {
  return "pshare/" + route.ip + ":" + std::to_string(route.port);
}

LcmEndpoint sendEndpoint(const ShareRoute& route, const TransportSettings& settings) {
  LcmEndpoint e;
  e.channel = shareChannel(route);
  if (settings.kind == TransportSettings::Kind::Tcpq)
    e.url = "tcpq://" + settings.hub;
  else if (route.isMulticast())
    e.url = udpmUrl(route.ip, route.port, 1);
  else
    e.url = udpmUrl(settings.point_group, route.port, route.isLoopback() ? 0 : 1);
  return e;
}

LcmEndpoint listenEndpoint(const ShareRoute& route, const TransportSettings& settings) {
  LcmEndpoint e;
  const std::string port = std::to_string(route.port);
  e.channel = route.isMulticast() ? "pshare/" + escapeDots(route.ip) + ":" + port
                                  : "pshare/[0-9.]+:" + port;
  if (settings.kind == TransportSettings::Kind::Tcpq)
    e.url = "tcpq://" + settings.hub;
  else if (route.isMulticast())
    e.url = udpmUrl(route.ip, route.port, 1);
  else  // the same URL as loopback sends to this port, so one LCM instance serves both
    e.url = udpmUrl(settings.point_group, route.port, 0);
  return e;
}

bool parseShareChannel(const std::string& channel, std::string& ip, unsigned& port) {
  if (!strBegins(channel, "pshare/")) return false;
  const std::string rest = channel.substr(7);
  const size_t colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0) return false;
  const std::string p = rest.substr(colon + 1);
  if (p.empty() || p.size() > 5 || p.find_first_not_of("0123456789") != std::string::npos)
    return false;
  ip = rest.substr(0, colon);
  port = static_cast<unsigned>(std::stoul(p));
  return port <= 65535;
}
